#include "saved_state.hpp"

#include <nlohmann/json.hpp>

#include <stdexcept>

namespace diddy::simulator {
namespace {

nlohmann::json robot_json(const RobotState& robot) {
    const Pose& pose = robot.pose;
    nlohmann::json json = {
        {"x", pose.x_m},
        {"y", pose.y_m},
        {"bearing_deg", pose.bearing_deg},
        {"velocity", pose.velocity_mps},
        {"angular_velocity_dps", pose.angular_velocity_dps},
        {"acceleration_mps2", pose.acceleration_mps2},
        {"left", robot.power.left_percent},
        {"right", robot.power.right_percent},
        {"step_index", robot.step_index},
        {"contacts", robot.contacts},
        {"battery_offset_volts", robot.battery_offset_volts},
        {"random_state", robot.random_state},
        {"chip_random_state", robot.chip_random_state},
    };
    nlohmann::json readings = nlohmann::json::object();
    for (const auto& [sensor, reading] : robot.last_readings) {
        readings[sensor] = {reading.x(), reading.y(), reading.z()};
    }
    json["last_readings"] = readings;
    if (robot.last_battery_volts) {
        json["last_battery_volts"] = *robot.last_battery_volts;
    }
    return json;
}

RobotState robot_from_json(const nlohmann::json& json) {
    RobotState robot;
    Pose& pose = robot.pose;
    pose.x_m = json.at("x").get<double>();
    pose.y_m = json.at("y").get<double>();
    pose.bearing_deg = json.at("bearing_deg").get<double>();
    pose.velocity_mps = json.at("velocity").get<double>();
    pose.angular_velocity_dps = json.at("angular_velocity_dps").get<double>();
    pose.acceleration_mps2 = json.at("acceleration_mps2").get<double>();
    robot.power = {json.at("left").get<int>(), json.at("right").get<int>()};
    robot.step_index = json.at("step_index").get<int64_t>();
    robot.random_state = json.at("random_state").get<std::string>();
    // Absent in the state of a simulator built before the sensor profiles: seeded afresh.
    if (json.contains("chip_random_state")) {
        robot.chip_random_state = json.at("chip_random_state").get<std::string>();
    }
    // Absent in the state of a simulator built before the fault schedule: nothing was stuck.
    if (json.contains("last_readings")) {
        for (const auto& [sensor, reading] : json.at("last_readings").items()) {
            robot.last_readings[sensor] = {reading.at(0).get<double>(), reading.at(1).get<double>(),
                                           reading.at(2).get<double>()};
        }
    }
    if (json.contains("last_battery_volts")) {
        robot.last_battery_volts = json.at("last_battery_volts").get<double>();
    }
    // Absent in the state of a simulator built before the map: no contact was possible.
    if (json.contains("contacts")) robot.contacts = json.at("contacts").get<int64_t>();
    // Absent in the state of a simulator built before the battery model: nothing drained or charged.
    if (json.contains("battery_offset_volts")) {
        robot.battery_offset_volts = json.at("battery_offset_volts").get<double>();
    }
    return robot;
}

}  // namespace

std::string to_json(const SavedState& state) {
    // The first robot's fields at the top, as a one-robot simulator has always saved them.
    nlohmann::json json = robot_json(state.robot);
    json["sim_utime"] = state.sim_utime;
    if (!state.robots.empty()) {
        nlohmann::json robots = nlohmann::json::array();
        for (const auto& [name, robot] : state.robots) {
            nlohmann::json entry = robot_json(robot);
            entry["name"] = name;
            robots.push_back(std::move(entry));
        }
        json["robots"] = robots;
    }
    if (state.obstacles) {
        nlohmann::json boxes = nlohmann::json::array();
        for (const auto& box : *state.obstacles) {
            boxes.push_back({{"name", box.name}, {"x_min", box.x_min}, {"y_min", box.y_min}, {"x_max", box.x_max},
                             {"y_max", box.y_max}});
        }
        json["obstacles"] = boxes;
    }
    return json.dump();  // doubles round-trip exactly
}

SavedState saved_state_from_json(const std::string& text) {
    try {
        const nlohmann::json json = nlohmann::json::parse(text);
        SavedState state;
        state.robot = robot_from_json(json);
        state.sim_utime = json.at("sim_utime").get<int64_t>();
        if (json.contains("robots")) {
            for (const auto& entry : json.at("robots")) {
                state.robots.push_back({entry.at("name").get<std::string>(), robot_from_json(entry)});
            }
        }
        if (json.contains("obstacles")) {
            state.obstacles.emplace();
            for (const auto& box : json.at("obstacles")) {
                state.obstacles->push_back({box.at("name").get<std::string>(), box.at("x_min").get<double>(),
                                            box.at("y_min").get<double>(), box.at("x_max").get<double>(),
                                            box.at("y_max").get<double>()});
            }
        }
        return state;
    } catch (const nlohmann::json::exception& error) {
        throw std::invalid_argument(std::string("saved simulator state is not usable: ") + error.what());
    }
}

}  // namespace diddy::simulator
