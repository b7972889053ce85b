#pragma once
// The prototype run as a batch run (diddy-host --config CONFIG --batch LOG, as
// scripts/run-prototype.sh --batch runs it): sim_lockstep's loop config in direct mode with a
// [batch] table (goto = [2.5, 3.5], within_s = 120), so that the host sends the GOTO itself,
// keeps every message in its process (memq://, nothing on LCM), writes them to an event log
// and exits when the route is over, printing diddy-ctl goto --wait's report. No benchmark
// socket is on any bus: the host is alone with its loop.

#include "bench_setup.hpp"
#include "sim_loop.hpp"

#include <string>

namespace diddy::bench {

struct BatchRun {
    double route_wall_s = 0;    // the host's own figure in its report line: GOTO to arrival, to 10 ms
    double process_wall_s = 0;  // diddy-host's start to its exit: loading, the route, stopping
    double sim_s = 0;           // the route's robot time, from the same line
    LoopLatencyReport loop;     // the simulator's report: lockstep timeouts

    double speed_up() const { return route_wall_s > 0 ? sim_s / route_wall_s : 0; }
};

// Run number `run`, its files in BUILD/bench/runs/FOLDER/runRUN; with `shared_thread` false
// the host is given --own-threads (its components a thread each, the path before the shared
// thread). Throws BenchError, naming the host's log, when it does not exit 0 or its report
// does not say it arrived.
BatchRun measure_batch_run(const BenchPaths& paths, const BenchOptions& options, bool shared_thread,
                           const std::string& folder, int run);

}  // namespace diddy::bench
