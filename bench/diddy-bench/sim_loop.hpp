#pragma once
// The simulation loop of the thesis's prototype run, as the sim scenarios start it: one
// diddy-host with sim time on and magnetometer, accelerometer, pathfinder, robot and
// simulator (last: its first step goes out when the others already listen), the robot at
// (1, 1) facing 90 (east), sent to (2.5, 3.5). Like config/prototype-run.toml, with the
// components of the benchmark's build and the simulator's latency report in the run folder.
//
//   raw sample -> magnetometer / accelerometer -> pathfinder -> robot -> simulator: 4 hops

#include "bench_setup.hpp"
#include "dbwriter_process.hpp"
#include "host_process.hpp"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace diddy::bench {

inline constexpr double kStartX = 1.0, kStartY = 1.0, kStartBearingDeg = 90.0;
inline constexpr double kDestinationX = 2.5, kDestinationY = 3.5;
inline constexpr int kLoopHops = 4;
inline constexpr int64_t kStepMs = 10;
inline const std::vector<std::string> kLoopComponents = {"magnetometer", "accelerometer", "pathfinder", "robot",
                                                         "simulator"};

// Where the pathfinder takes its measurements from: "direct" (DIDDY_MEASUREMENT) or
// "whiteboard" (after each DIDDY_DB_COMMIT, from the file a diddy-dbwriter writes). Always
// written into the config: the pathfinder's own default has changed before.
struct LoopSource {
    std::string source = "direct";
    std::filesystem::path database;  // whiteboard only
    std::string estimator = "fused";  // the pathfinder's: "fused" or "dead_reckoning"
};

// What the sim scenarios vary besides the rate: where the pathfinder reads, whether the host
// hands its components' messages to each other directly, and whether its components share
// one thread (the default with sim time on) or run a thread each (the path before it).
struct LoopVariant {
    bool whiteboard = false;       // [pathfinder] source = "whiteboard", a diddy-dbwriter beside the host
    bool in_host_delivery = true;  // [host] in_host_delivery; false: every hop out on LCM and back
    bool shared_thread = true;     // [host] shared_thread; false: a thread per component
    std::string describe() const;  // e.g. "whiteboard, in-host delivery off, one shared thread"
};

// The config of the loop: [host] sim_time, in_host_delivery and shared_thread from `variant`
// (always written, as source is), [simulator] at `rate` (0 = lockstep) writing its latency
// report to `latency_report`, [pathfinder] at the same start, reading `source` (variant's
// whiteboard is not read here: the source says it).
toml::table sim_loop_config(double rate, const std::filesystem::path& latency_report, const LoopSource& source = {},
                            const LoopVariant& variant = {});

// Throws BenchError unless the host's log says its components run as `shared_thread` asks
// (its start-up line: "components share one thread" or "a thread per component"), so that
// no comparison measures the same path twice.
void check_thread_mode(const std::filesystem::path& host_log, bool shared_thread);

// The pathfinder's source of a run in `workspace`: direct, or for `whiteboard` a fresh
// WORKSPACE/whiteboard.db and a diddy-dbwriter on it, started here, before the host, and
// subscribed when this returns. Stop the writer (writer->stop()) after the host.
struct LoopSourceSetup {
    LoopSource source;
    std::unique_ptr<DbwriterProcess> writer;  // whiteboard only
};
LoopSourceSetup prepare_loop_source(const BenchPaths& paths, const Workspace& workspace, const std::string& lcm_url,
                                    bool whiteboard, const std::string& estimator);

// The host, its components loaded in kLoopComponents' order from BUILD/components/.
HostLaunch sim_loop_launch(const BenchPaths& paths, const std::string& name, const std::string& lcm_url,
                           const std::filesystem::path& config, const std::filesystem::path& log);

// What the simulator writes at on_stop: sensor-to-actuator latency, from publishing a
// step's raw samples to the first engine power carrying their utime.
struct LoopLatencyReport {
    int64_t count = 0;
    double p50_us = 0, p99_us = 0, max_us = 0;
    int64_t lockstep_timeouts = 0;
    int64_t clamped_powers = 0;
};

// Throws BenchError when the file is missing or is not the simulator's report.
LoopLatencyReport read_loop_latency_report(const std::filesystem::path& file);

}  // namespace diddy::bench
