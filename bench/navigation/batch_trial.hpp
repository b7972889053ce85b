#pragma once
// One seeded run of the navigation as a batch run (diddy-host --batch, docs/simulation.md):
// the real components, loaded by a real host, on one shared thread in lockstep, the route and
// the limit of robot time from the run's [batch] table, the result from its --json report.
// The in-process trial (navigation_trial.hpp) runs the same logic without the host; this one
// measures what a user's own batch runs cost, and checks that the two agree.

#include "navigation_trial.hpp"

#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace diddy::navigation {

struct BatchTrialSettings {
    std::filesystem::path host;             // build/bin/diddy-host
    std::filesystem::path folder;           // the run's config, report and host log (overwritten by the next run)
    std::string simulator_lines;            // [simulator] keys, as for the in-process trial
    std::string pathfinder_lines;           // [pathfinder] keys
    std::array<double, 3> magnetometer_offset_ut{};  // calibrate_magnetometer's, as [magnetometer] offset_ut
    std::vector<pathfinder::Waypoint> route;
    double max_seconds = 400.0;             // [batch] within_robot_s
    double destination_margin_m = 0.10;     // for within_margin, as the in-process trial's
};

// Throws std::runtime_error naming the host's log when the run does not give a report (it did
// not start, a config mistake, a crash).
TrialResult run_batch_trial(const BatchTrialSettings& settings);

}  // namespace diddy::navigation
