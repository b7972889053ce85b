#pragma once
// Sensor-to-actuator latency of the loop in real time: the prototype run's host with sim
// time on and [simulator] rate = 1.0 (a step every 10 ms of wall time, samples at 100 Hz),
// the robot sent to (2.5, 3.5). Once the pathfinder has taken the GOTO the benchmark leaves
// the bus, so that only the host is woken by the loop's messages; after the window it
// stops the host with SIGTERM and reads the simulator's latency report.

#include "bench_setup.hpp"
#include "dbwriter_process.hpp"
#include "sim_loop.hpp"

#include <optional>
#include <string>

namespace diddy::bench {

struct LoopLatencyMeasurement {
    LoopLatencyReport loop;        // from the simulator's start to its stop, the start-up included
    double window_s = 0;           // GOTO taken to SIGTERM, with the benchmark off the bus
    bool driving_at_end = false;   // the pathfinder still showed the route when the window ended
    std::optional<DbwriterTotals> writer;  // whiteboard mode: the dbwriter's count at exit
};

// `folder` under the runs; with variant.whiteboard the pathfinder reads source = "whiteboard"
// from BUILD/bench/runs/FOLDER/whiteboard.db, written by a diddy-dbwriter started before the
// host and stopped after it; else source = "direct". variant.in_host_delivery and variant.shared_thread go into [host].
LoopLatencyMeasurement measure_loop_latency(const BenchPaths& paths, const BenchOptions& options, int port,
                                            const std::string& folder = "sim_latency", const LoopVariant& variant = {});

}  // namespace diddy::bench
