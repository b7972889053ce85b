#pragma once
// The figures of one run, and the Markdown table they are printed as (to paste into bench/README.md).

#include "adaptation_scenario.hpp"
#include "bench_setup.hpp"
#include "deadman_scenario.hpp"
#include "footprint_scenario.hpp"
#include "hop_samples.hpp"
#include "hw_io_scenario.hpp"
#include "isolation_scenario.hpp"
#include "reload_scenario.hpp"
#include "sim_batch_scenario.hpp"
#include "sim_latency_scenario.hpp"
#include "sim_limit_scenario.hpp"
#include "sim_lockstep_scenario.hpp"
#include "sim_whiteboard_scenario.hpp"
#include "sqlite_raw_scenario.hpp"
#include "wb_commit_latency_scenario.hpp"
#include "wb_ingest_lcm_scenario.hpp"
#include "wb_ingest_scenario.hpp"
#include "wb_step_scenario.hpp"
#include "whiteboard_bench.hpp"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace diddy::bench {

// The runs of one lockstep scenario (sim_lockstep, sim_lockstep_lcm, sim_lockstep_own,
// sim_lockstep_whiteboard, ...), which take turns run by run.
struct LockstepSeries {
    std::string scenario;
    LoopVariant variant;
    std::vector<LockstepRun> runs;
};

// The runs of sim_batch (one shared thread) or sim_batch_own (a thread per component), which
// take their turns with the lockstep scenarios'.
struct BatchSeries {
    std::string scenario;
    bool shared_thread = true;
    std::vector<BatchRun> runs;
};

struct BenchResults {
    BenchOptions options;
    std::string started_at;                  // local time
    std::string load_before, load_after;     // /proc/loadavg: was the machine quiet?
    // one_host with in-host delivery on (the default), one_host_lcm the same with it off
    // one_host_shared: one_host with both components on one shared thread ([host] shared_thread)
    std::optional<HopSummary> raw_lcm, one_host, one_host_lcm, one_host_shared, two_hosts, isolated_hop;
    std::optional<ReloadMeasurement> reload;
    std::vector<HostFootprint> footprint;
    std::optional<LimitMeasurement> limit;  // sim_limit: the lockstep figures' fraction is of its median
    std::vector<LockstepSeries> lockstep;  // those that ran: direct on, off, own threads, whiteboard ...
    std::vector<BatchSeries> batch;        // those that ran: shared thread, own threads
    // in-host delivery on, the same with a thread per component, in-host delivery off
    std::optional<LoopLatencyMeasurement> loop_latency, loop_latency_own, loop_latency_lcm;
    std::optional<IngestRate> raw_sqlite;
    std::optional<InProcessIngest> in_process_ingest;
    std::vector<LcmIngestStep> lcm_ingest;
    std::vector<CommitLatency> commit_latency;
    std::optional<WhiteboardStep> whiteboard_step;  // wb_step
    std::optional<WhiteboardLoopLatency> whiteboard_loop;
    std::optional<AdaptationMeasurement> adaptation;
    std::optional<HwIoMeasurement> hw_io;
    std::optional<DeadmanMeasurement> deadman;
    std::optional<IsolationMeasurement> isolation;
    std::map<std::string, std::string> failed;  // scenario -> why it could not run
};

std::string render_markdown(const BenchResults& results);

}  // namespace diddy::bench
