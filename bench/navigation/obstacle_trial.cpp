#include "obstacle_trial.hpp"

#include "batch_trial.hpp"
#include "navigation_trial.hpp"
#include "settings_from_config.hpp"  // the simulator's
#include "ultrasonic_settings.hpp"

#include <diddy/config.hpp>

#include <fstream>
#include <sstream>
#include <vector>

namespace diddy::navigation {
namespace {

// The DiddyBorg's front bumper (the simulator's usual modules but the rear one), as
// tests/e2e/sim_avoidance.sh has it, each read by a range component of this name.
struct Module {
    const char* instance;
    simulator::UltrasonicModule mount;
};
std::vector<Module> front_modules() {
    const auto usual = simulator::diddyborg_ultrasonic_modules();  // front, front-left, front-right, rear
    return {{"range_front", usual[0]}, {"range_left", usual[1]}, {"range_right", usual[2]}};
}

std::string pose_lines(const Scenario& scenario) {
    std::ostringstream text;
    text.precision(17);
    text << "start_x = " << scenario.start.x << "\nstart_y = " << scenario.start.y
         << "\nstart_bearing_deg = " << scenario.start_bearing_deg << "\n";
    return text.str();
}

// What the host's log says of the pathfinder, read once.
struct PathfinderLog {
    std::string giving_up;  // the last line saying why it gave up ("boxed in: ..."), or ""
    int back_offs = 0;      // it logs each back-off's end, unthrottled
};

PathfinderLog read_pathfinder_log(const std::filesystem::path& log) {
    std::ifstream file(log);
    std::string line;
    PathfinderLog found;
    while (std::getline(file, line)) {
        if (line.find("boxed in") != std::string::npos || line.find("dropped the route") != std::string::npos) {
            found.giving_up = line;
        }
        if (line.find("/pathfinder] backed off ") != std::string::npos) ++found.back_offs;
    }
    return found;
}

}  // namespace

std::string scenario_simulator_lines(const ObstacleTrialSettings& settings) {
    std::ostringstream text;
    text.precision(17);
    text << "sensors = \"xloborg\"\nseed = " << settings.seed << "\nlockstep_timeout_ms = 10000\n"
         << pose_lines(settings.scenario) << "map = \"" << settings.map.string() << "\"\n";
    if (const auto& box = settings.scenario.box) {
        text << "obstacles = [[" << box->x_min << ", " << box->y_min << ", " << box->x_max << ", " << box->y_max << "]]\n";
    }
    for (const auto& [instance, module] : front_modules()) {
        text << "[[simulator.ultrasonic]]\nsocket = " << module.socket << "\nx_m = " << module.x_m
             << "\ny_m = " << module.y_m << "\nyaw_deg = " << module.yaw_deg << "\n";
    }
    return text.str();
}

ObstacleTrialResult run_obstacle_trial(const ObstacleTrialSettings& settings) {
    BatchTrialSettings run;
    run.host = settings.host;
    run.folder = settings.folder;
    run.simulator_lines = scenario_simulator_lines(settings);
    run.pathfinder_lines = pose_lines(settings.scenario) + "map = \"" + settings.map.string() + "\"\n";
    // The magnetometer calibrated as a user does it, on the same seed's robot (its chip's
    // offsets and hard iron); in an open world, so that turning in place touches nothing.
    const std::string calibration_lines = "sensors = \"xloborg\"\nseed = " + std::to_string(settings.seed) + "\n";
    const auto simulator = simulator::settings_from_config(Config("simulator", toml::parse(calibration_lines)));
    run.magnetometer_offset_ut = calibrate_magnetometer(simulator).offset_ut;
    run.route = {{settings.scenario.goal.x, settings.scenario.goal.y}};
    run.max_seconds = settings.max_seconds;
    std::ostringstream tables;
    for (const auto& [instance, module] : front_modules()) {
        run.more_instances.push_back(std::string(instance) + "=range.so");
        tables << "[" << instance << "]\nmodule = " << module.socket << "\nx_m = " << module.x_m
               << "\ny_m = " << module.y_m << "\nyaw_deg = " << module.yaw_deg << "\n";
    }
    run.more_tables = tables.str();
    run.event_log = settings.folder / "run.lcmlog";

    const BatchOutcome outcome = run_batch(run);
    ObstacleTrialResult result;
    result.finished = outcome.result.finished;
    result.within_margin = outcome.result.within_margin;
    result.exit_code = outcome.exit_code;
    result.error_m = outcome.result.error_m;
    const PathfinderLog log = read_pathfinder_log(settings.folder / "host.log");
    if (!result.within_margin) {
        result.reason = outcome.message;
        if (!log.giving_up.empty()) result.reason += (result.reason.empty() ? "" : " | ") + log.giving_up;
    }
    result.back_offs = log.back_offs;
    result.truth = read_truth(run.event_log);
    return result;
}

}  // namespace diddy::navigation
