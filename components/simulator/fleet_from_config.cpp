#include "fleet_from_config.hpp"

#include "config_entry.hpp"
#include "random_streams.hpp"

#include "map_error.hpp"

#include <diddy/known_keys.hpp>
#include <diddy/robot_name.hpp>

#include <fmt/format.h>

namespace diddy::simulator {
namespace {

constexpr const char* kRobotKeys = "name, start_x, start_y, start_bearing_deg and, optionally, battery_volts";

RobotStart read_robot(const ConfigEntry& entry) {
    const EntryReader reader(*entry.table, entry.where);
    static const diddy::KnownKeys known{"name", "start_x", "start_y", "start_bearing_deg", "battery_volts"};
    if (const auto unknown = known.unknown_in(*entry.table, entry.places); !unknown.empty()) {
        reader.refuse(diddy::KnownKeys::describe(unknown) + "; a robot has " + kRobotKeys);
    }
    RobotStart robot;
    robot.name = reader.string("name", "its name, which its channels end in, e.g. name = \"r1\"");
    if (const std::string problem = robot_name_problem(robot.name); !problem.empty()) reader.refuse(problem);
    robot.start.x_m = reader.number("start_x", "metres east where it starts, e.g. start_x = 1.0");
    robot.start.y_m = reader.number("start_y", "metres north where it starts, e.g. start_y = 1.0");
    robot.start.bearing_deg = reader.number_in("start_bearing_deg",
                                               "the compass bearing it starts facing, e.g. start_bearing_deg = 90",
                                               diddy::between(0, 360));
    if (reader.find("battery_volts") != nullptr) {
        robot.battery_volts = reader.number_in("battery_volts",
                                               "its battery at the start, e.g. battery_volts = 11.2; leave it out "
                                               "for the world's battery_volts",
                                               diddy::at_least(0.0));
    }
    return robot;
}

}  // namespace

void fleet_from_config(const diddy::Config& config, SimulatorSettings& settings) {
    const auto entries = config_entries(config, "robots", "name", "robot", kRobotKeys);
    if (entries.empty()) return;
    const std::string section = config.section();
    for (const char* key : {"start_x", "start_y", "start_bearing_deg"}) {
        if (config.contains(key)) {
            throw diddy::ConfigError(fmt::format(
                "config [{}] {}: the start of the robot with no name, but the world's robots are [[{}.robots]] "
                "tables; give each its start there and remove {}",
                section, key, section, key));
        }
    }
    for (const ConfigEntry& entry : entries) {
        RobotStart robot = read_robot(entry);
        const EntryReader reader(*entry.table, entry.where);
        const map::Pose pose{robot.start.x_m, robot.start.y_m, robot.start.bearing_deg};
        for (const RobotStart& other : settings.robots) {
            if (other.name == robot.name) {
                reader.refuse("robot " + robot.name + " is named twice: give each its own name");
            }
            if (map::footprints_overlap(settings.footprint, pose, {other.start.x_m, other.start.y_m,
                                                                   other.start.bearing_deg})) {
                reader.refuse(fmt::format("{} would start on top of {} at ({:g}, {:g}): start them at least {:.2f} m "
                                          "apart",
                                          robot.name, other.name, other.start.x_m, other.start.y_m,
                                          2.0 * settings.footprint.turning_reach_m()));
            }
        }
        if (settings.world) {
            try {
                map::check_start_pose(*settings.world, settings.footprint, pose);
            } catch (const map::MapError& error) {
                reader.refuse(error.what());
            }
        }
        settings.robots.push_back(std::move(robot));
    }
}

SimulatorSettings robot_settings(const SimulatorSettings& world, const RobotStart& robot) {
    SimulatorSettings settings = world;
    settings.start = robot.start;
    if (robot.battery_volts) settings.battery_volts = *robot.battery_volts;
    if (!robot.name.empty()) {
        uint64_t name_hash = 0xcbf29ce484222325ull;  // FNV-1a
        for (const char c : robot.name) name_hash = (name_hash ^ static_cast<unsigned char>(c)) * 0x100000001b3ull;
        settings.seed = mixed_seed(world.seed, name_hash);
    }
    return settings;
}

}  // namespace diddy::simulator
