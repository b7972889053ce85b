#pragma once
// The limit of a lockstep run: the thesis's prototype run with the same logic its components
// run, called in one thread in a fixed order per step, the same messages (the generated
// lcmtypes) handed on by value: no LCM, no host, no threads, no sleeping. What a step costs
// when it costs only its computation, the figure every lockstep figure is set beside
// (bench/README.md "The figures").
//
// One step, in the order a lockstep host's messages take (simulator_component.cpp and the
// others wire the same calls to the bus):
//   Stepper (simulator_logic) -> raw_magnetometer_t (raw_sample_messages.hpp) -> field_bearing_deg (magnetometer_logic)
//   -> measurement_t; raw_accelerometer_t -> acceleration_of (accelerometer_logic) ->
//   measurement_t; each -> Pathfinder::on_measurement (pathfinder_logic) -> physical_state_t
//   -> engine_power_for (robot_logic) -> engine_power_t -> the pathfinder and the Stepper,
//   which steps again once the step is settled (as Context::when_settled says in a host).
//   The pathfinder's silence check runs every stale_check_period_ms of sim time, before the
//   step that reaches it.
// Left out, being the host's and not the step's: the sensors' plausibility check of a raw
// sample's utime against the host's clock, log lines, problem reports.

#include "pathfinder_config.hpp"
#include "simulator_settings.hpp"

#include <cstdint>
#include <filesystem>
#include <vector>

namespace diddy::limit {

struct LimitSettings {
    simulator::SimulatorSettings simulator;
    pathfinder::ComponentSettings pathfinder;
    double destination_x = 2.5, destination_y = 3.5;  // scripts/run-prototype.sh's
    double max_sim_seconds = 120.0;  // of robot time; as the benchmark's and the script's arrival timeout
};

// The [simulator] and [pathfinder] tables of a host's config file (config/prototype-run.toml),
// read with the components' own readers; [pathfinder] source "direct" whatever the file says
// (the limit has no whiteboard). The magnetometer, accelerometer and robot run at their
// defaults: a file with a table for any of them is refused (std::invalid_argument), as are an
// unreadable file and a simulator not in lockstep.
LimitSettings limit_settings_from_file(const std::filesystem::path& config);

struct LimitRun {
    bool arrived = false;  // the route is over: no destination, STOPPED, standing (as the benchmark's RouteWatch)
    double sim_s = 0;      // robot time from the first physical state to the one that showed it over
    int64_t steps = 0;     // simulator steps run
    double stepped_s = 0;  // the robot time they simulated
    double wall_s = 0;     // the whole loop
    double estimate_x = 0, estimate_y = 0;  // the pathfinder's estimate in that state
    double truth_x = 0, truth_y = 0;        // the true robot then
    std::vector<double> step_ns;            // each step's cost, when asked for

    double steps_per_second() const { return wall_s > 0 ? static_cast<double>(steps) / wall_s : 0; }
    double speed_up() const { return wall_s > 0 ? stepped_s / wall_s : 0; }  // x real time
};

// record_steps: time every step (two clock reads a step) into step_ns.
LimitRun run_limit(const LimitSettings& settings, bool record_steps = false);

}  // namespace diddy::limit
