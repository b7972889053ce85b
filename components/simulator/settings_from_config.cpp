#include "settings_from_config.hpp"

#include "fleet_from_config.hpp"

#include "faults_from_config.hpp"
#include "sensor_profile_from_config.hpp"
#include "ultrasonic_from_config.hpp"

#include <diddy/refusals.hpp>

#include "lane_error.hpp"  // diddy::lanes's
#include "lane_file.hpp"
#include "map_error.hpp"
#include "map_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <string>

namespace diddy::simulator {
namespace {

Eigen::Vector3d vector(const diddy::Config& config, const std::string& key, const Eigen::Vector3d& fallback) {
    const auto values = config.get_array<3>(key, {fallback.x(), fallback.y(), fallback.z()});
    return {values[0], values[1], values[2]};
}

// `fallback`: the sensor profile's (its stddev is the profile's, the rest 0).
NoiseParameters noise(const diddy::Config& config, const std::string& prefix, const std::string& unit,
                      const NoiseParameters& fallback) {
    NoiseParameters noise;
    noise.stddev = config.get<double>(prefix + "_noise_" + unit, fallback.stddev, diddy::at_least(0.0));  // a standard deviation
    noise.bias = vector(config, prefix + "_bias_" + unit, fallback.bias);
    // A probability up to, not including, 1: a sensor that never reports is not a model.
    noise.dropout = config.get<double>(prefix + "_dropout", fallback.dropout, diddy::Range{0.0, 1.0, true, false});
    return noise;
}

// Each name is what its samples carry in DIDDY_RAW_MAG's `sensor` and what a fault names it by.
std::vector<std::string> magnetometer_names(const diddy::Config& config, const std::vector<std::string>& fallback) {
    constexpr std::size_t max_length = 64;
    const std::vector<std::string> names = config.get_strings("magnetometers", fallback);
    for (std::size_t i = 0; i < names.size(); ++i) {
        const std::string& name = names[i];
        const std::string entry = "config [" + config.section() + "] magnetometers: entry " + std::to_string(i + 1) +
                                  " (\"" + diddy::printable(name, max_length) + "\")";
        std::string wrong;
        if (name.empty()) {
            wrong = "is empty";
        } else if (name.size() > max_length) {
            wrong = "has " + std::to_string(name.size()) + " characters";
        } else if (!std::all_of(name.begin(), name.end(), [](char c) { return c >= 0x20 && c <= 0x7e; })) {
            wrong = "has a character that is not printable ASCII (shown as ?)";
        } else if (std::find(names.begin(), names.begin() + static_cast<std::ptrdiff_t>(i), name) !=
                   names.begin() + static_cast<std::ptrdiff_t>(i)) {
            wrong = "names a magnetometer already listed";
        } else if (name == accelerometer_name || name == battery_name) {
            wrong = "is what the fault schedule calls the " +
                    std::string(name == battery_name ? "battery" : "accelerometer");
        }
        if (!wrong.empty()) {
            throw diddy::ConfigError(entry + " " + wrong + ": give each magnetometer a name of its own, 1 to " +
                                     std::to_string(max_length) + " printable characters, other than \"" +
                                     accelerometer_name + "\" and \"" + battery_name +
                                     "\"; fix the value in the host's config file");
        }
    }
    return names;
}

// The obstacles of config, `obstacles = [[x_min, y_min, x_max, y_max], ...]`, named
// obstacle-1, obstacle-2, ... as listed; each checked on the map and off the start pose.
std::vector<map::Box> read_obstacles(const diddy::Config& config, const SimulatorSettings& settings) {
    const auto corners = config.get_arrays<4>("obstacles");
    if (corners.empty()) return {};
    if (!settings.map) {
        throw diddy::ConfigError("config [" + config.section() + "] obstacles: obstacles need a map to stand on; set "
                                 "map = \"maps/arena.yaml\" (the empty arena) or another map");
    }
    std::vector<map::Box> boxes;
    const map::Pose start{settings.start.x_m, settings.start.y_m, settings.start.bearing_deg};
    for (std::size_t i = 0; i < corners.size(); ++i) {
        const auto& c = corners[i];
        map::Box box{"obstacle-" + std::to_string(i + 1), c[0], c[1], c[2], c[3]};
        const std::string where = "config [" + config.section() + "] obstacles entry " + std::to_string(i + 1) + ": ";
        if (auto problem = map::box_problem(*settings.map, box)) {
            throw diddy::ConfigError(where + *problem + "; fix the entry in the host's config file");
        }
        // With [[simulator.robots]] tables fleet_from_config checks each robot's start instead.
        if (!config.table().contains("robots") &&
            map::where_blocked(map::with_obstacles(*settings.map, {box}), settings.footprint, start)) {
            throw diddy::ConfigError(fmt::format("{}{} covers the robot's start pose ({:g}, {:g}): move the obstacle "
                                                 "or start_x/start_y",
                                                 where, map::describe(box), start.x, start.y));
        }
        boxes.push_back(box);
    }
    return boxes;
}

// The map, when one is configured, and the start pose checked on it: a start in a wall or
// beyond the map's edge is refused here, before the first step, with the pixel and the fix.
void read_world(const diddy::Config& config, SimulatorSettings& settings) {
    settings.footprint.length =
        config.get<double>("footprint_length_m", settings.footprint.length, diddy::between(0.01, 10.0));
    settings.footprint.width = config.get<double>("footprint_width_m", settings.footprint.width, diddy::between(0.01, 10.0));
    settings.world_file = config.get<std::string>("map", "");
    if (!settings.world_file.empty()) {
        try {
            auto grid = std::make_shared<const map::OccupancyGrid>(map::load_map(settings.world_file));
            if (!config.table().contains("robots")) {  // else each robot's start, in fleet_from_config
                map::check_start_pose(*grid, settings.footprint,
                                      {settings.start.x_m, settings.start.y_m, settings.start.bearing_deg});
            }
            settings.map = std::move(grid);
        } catch (const map::MapError& error) {
            throw diddy::ConfigError("config [" + config.section() + "] map = \"" + settings.world_file +
                                     "\": " + error.what());
        }
    }
    settings.obstacles = read_obstacles(config, settings);
    if (settings.map) {
        settings.world = settings.obstacles.empty()
                             ? settings.map
                             : std::make_shared<const map::OccupancyGrid>(map::with_obstacles(*settings.map, settings.obstacles));
    }
}

// The chargers: the places of kind "charger" of the lane drawing at `file` (a missing file is
// refused by read_lane_drawing, with the fix, as for traffic's and the dispatcher's lanes).
std::vector<Charger> read_chargers(const diddy::Config& config, const std::string& file) {
    const std::string key = "config [" + config.section() + "] lanes = \"" + file + "\": ";
    traffic::LoadedLanes lanes;
    try {
        lanes = traffic::load_lanes(file);
    } catch (const traffic::LaneError& error) {
        throw diddy::ConfigError(key + error.what());
    }
    std::vector<Charger> chargers;
    for (const traffic::LaneNode& node : lanes.graph.nodes()) {
        if (node.place == "charger") chargers.push_back({node.name, node.x, node.y});
    }
    if (chargers.empty()) {
        throw diddy::ConfigError(key + "the drawing has no charger, so no robot could charge: add a place with kind = "
                                       "\"charger\" at a point of a lane (docs/traffic.md), or leave lanes out");
    }
    return chargers;
}

// The battery: the fault schedule's closed form from its start and drain, and what the motors and
// the chargers add to it step by step (battery_model.hpp).
void read_battery(const diddy::Config& config, SimulatorSettings& settings) {
    settings.battery_volts = config.get<double>("battery_volts", settings.battery_volts);
    settings.battery_drain_v_per_s = config.get<double>("battery_drain_v_per_s", settings.battery_drain_v_per_s);
    BatteryLoad& battery = settings.battery;
    battery.motor_drain_v_per_s =
        config.get<double>("battery_motor_drain_v_per_s", battery.motor_drain_v_per_s, diddy::at_least(0.0));
    battery.charge_v_per_s = config.get<double>("charge_v_per_s", battery.charge_v_per_s, diddy::above(0.0));
    battery.charger_reach_m = config.get<double>("charger_reach_m", battery.charger_reach_m, diddy::above(0.0));
    battery.full_volts = config.get<double>("battery_full_volts", battery.full_volts, diddy::above(0.0));
    settings.lanes_file = config.get<std::string>("lanes", settings.lanes_file);
    if (!settings.lanes_file.empty()) battery.chargers = read_chargers(config, settings.lanes_file);
}

}  // namespace

void world_from_config(const diddy::Config& config, SimulatorSettings& settings) {
    read_world(config, settings);
    settings.ultrasonic = ultrasonic_from_config(config, settings.world != nullptr);
}

SimulatorSettings settings_from_config(const diddy::Config& config) {
    SimulatorSettings settings;
    settings.start.x_m = config.get<double>("start_x", settings.start.x_m);
    settings.start.y_m = config.get<double>("start_y", settings.start.y_m);
    settings.start.bearing_deg = config.get<double>("start_bearing_deg", settings.start.bearing_deg);

    DynamicsParameters& dynamics = settings.dynamics;
    dynamics.acceleration_mps2 = config.get<double>("acceleration_mps2", dynamics.acceleration_mps2, diddy::above(0.0));
    // A magnitude: the thesis's -0.04 is braking_mps2 = 0.04.
    dynamics.braking_mps2 = config.get<double>("braking_mps2", dynamics.braking_mps2, diddy::above(0.0));
    dynamics.top_speed_mps = config.get<double>("top_speed_mps", dynamics.top_speed_mps, diddy::at_least(0.0));
    dynamics.rotation_dps = config.get<double>("rotation_dps", dynamics.rotation_dps, diddy::at_least(0.0));
    dynamics.track_width_m = config.get<double>("track_width_m", dynamics.track_width_m, diddy::above(0.0));

    settings.step_ms = config.get<int64_t>("step_ms", settings.step_ms, diddy::duration_ms());
    settings.sensor_rate_hz = config.get<double>("sensor_rate_hz", settings.sensor_rate_hz, diddy::above(0.0));
    // After sensor_rate_hz (accel_rate_hz defaults to it), before mag_noise_ut (the profile sets its default).
    sensor_profile_from_config(config, settings);

    settings.earth_field_ut = vector(config, "earth_field_ut", settings.earth_field_ut);  // [east, north, up]
    settings.magnetometers = magnetometer_names(config, settings.magnetometers);
    settings.magnetometer = noise(config, "mag", "ut", settings.magnetometer);
    settings.accelerometer = noise(config, "accel", "mps2", settings.accelerometer);
    settings.seed = static_cast<uint64_t>(config.get<int64_t>("seed", static_cast<int64_t>(settings.seed)));
    read_battery(config, settings);
    settings.temperature_c = config.get<double>("temperature_c", settings.temperature_c);

    settings.start_utime = config.get<int64_t>("start_utime", settings.start_utime, diddy::between(0, 1e15));
    // 0 is lockstep; above it, sim seconds per wall second.
    settings.rate = config.get<double>("rate", settings.rate, diddy::at_least(0.0));
    settings.lockstep_timeout_ms =
        config.get<int64_t>("lockstep_timeout_ms", settings.lockstep_timeout_ms, diddy::duration_ms());
    settings.lockstep_poll_ms = config.get<int64_t>("lockstep_poll_ms", settings.lockstep_poll_ms, diddy::duration_ms());
    // The robot's motor drivers take the same key with the same default.
    settings.deadman_ms = config.get<int64_t>("deadman_ms", settings.deadman_ms, diddy::duration_ms());
    settings.latency_report_path = config.get<std::string>("latency_report_path", settings.latency_report_path);
    settings.faults = faults_from_config(config, settings.magnetometers);
    world_from_config(config, settings);  // after the start pose, which it checks
    fleet_from_config(config, settings);  // after the world, which its starts are checked on
    return settings;
}

}  // namespace diddy::simulator
