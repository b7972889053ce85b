#pragma once
// The thesis's prototype run in lockstep ([simulator] rate = 0): how much faster than real
// time the whole loop drives the robot from (1, 1) to (2.5, 3.5). Each run is a fresh host;
// the benchmark sends the GOTO and watches the pathfinder's physical state until the route
// is over, as `diddy-ctl goto 2.5 3.5 --wait` does (so its socket is on the bus throughout).
// The variant says where the pathfinder reads (direct, or the whiteboard a diddy-dbwriter
// started beside the host writes), whether the host delivers in-host, and whether its
// components share one thread.

#include "bench_setup.hpp"
#include "dbwriter_process.hpp"
#include "sim_loop.hpp"

#include <optional>
#include <string>

namespace diddy::bench {

struct LockstepRun {
    double wall_s = 0;             // GOTO sent to the physical state that showed the route over
    double sim_s = 0;              // robot time: that state's utime minus the first one's after the GOTO
    double truth_distance_m = -1;  // the true robot from (2.5, 3.5) at arrival; < 0 unknown
    double estimate_distance_m = 0;  // the pathfinder's estimate from it
    LoopLatencyReport loop;        // the simulator's report: lockstep timeouts, the loop in lockstep
    std::optional<DbwriterTotals> writer;  // whiteboard: the dbwriter's count at exit

    double speed_up() const { return wall_s > 0 ? sim_s / wall_s : 0; }
    double steps_per_wall_second() const { return wall_s > 0 ? sim_s * 1000.0 / kStepMs / wall_s : 0; }
};

// Run number `run` of `variant`, in a fresh host (and dbwriter) whose files go to
// BUILD/bench/runs/FOLDER/runRUN.
LockstepRun measure_lockstep_run(const BenchPaths& paths, const BenchOptions& options, int port,
                                 const LoopVariant& variant, const std::string& folder, int run);

}  // namespace diddy::bench
