#pragma once
// One run of the obstacle benchmark as a batch run of the real components (batch_trial.hpp):
// the simulator on the scenario's map with its box and three HC-SR04s on the front bumper
// (tests/e2e/sim_avoidance.sh's), a range component for each, the pathfinder planning on the
// map, on realistic sensors (xloborg, the magnetometer calibrated as a user does it). What the
// true robot did comes from the run's event log (truth_log.hpp).

#include "obstacle_scenario.hpp"
#include "truth_log.hpp"

#include <cstdint>
#include <filesystem>
#include <string>

namespace diddy::navigation {

struct ObstacleTrialSettings {
    std::filesystem::path host;     // build/bin/diddy-host
    std::filesystem::path folder;   // the run's config, logs and report (overwritten by the next run)
    std::filesystem::path map;      // the map's YAML, as [simulator] and [pathfinder] map
    Scenario scenario;
    std::uint64_t seed = 1;         // [simulator] seed
    double max_seconds = 600.0;     // of robot time
};

struct ObstacleTrialResult {
    bool finished = false;          // the pathfinder reached the goal and stopped
    bool within_margin = false;     // and the true robot stands within destination_margin_m, in x and in y
    int exit_code = 0;              // the batch run's (diddy-ctl goto --wait's)
    std::string reason;             // why it did not arrive, the report's and the pathfinder's words
    double error_m = 0.0;           // true final position to the goal
    int back_offs = 0;              // the safety layer backed the robot off this often (its log)
    TruthTrack truth;
};

// Throws std::runtime_error (naming the host's log) when the run gives no report.
ObstacleTrialResult run_obstacle_trial(const ObstacleTrialSettings& settings);

// The config text's [simulator] lines of a scenario (for a user to rerun one by hand the
// benchmark leaves the last run's config in its folder: run.toml).
std::string scenario_simulator_lines(const ObstacleTrialSettings& settings);

}  // namespace diddy::navigation
