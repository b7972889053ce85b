#pragma once
// What whiteboard mode adds to sensor-to-actuator latency: the sim_latency loop (100 Hz in
// real time, --latency-seconds) run twice back to back, [pathfinder] source = "direct" on
// `port`, then source = "whiteboard" on `port` + 1 with a diddy-dbwriter on a fresh
// database in the run folder. In whiteboard mode a step's samples take one hop more
// (sensor -> dbwriter, commit, DIDDY_DB_COMMIT -> pathfinder, which reads the rows).

#include "sim_latency_scenario.hpp"

namespace diddy::bench {

struct WhiteboardLoopLatency {
    LoopLatencyMeasurement direct, whiteboard;
};

WhiteboardLoopLatency measure_whiteboard_loop_latency(const BenchPaths& paths, const BenchOptions& options, int port);

}  // namespace diddy::bench
