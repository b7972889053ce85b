#pragma once
// The channels bus-fuzzer publishes on and the type each one carries: the bus contract
// (core/sdk/include/diddy/channels.hpp names most of them; this table is the brief's list).

#include "hostile_packets.hpp"

#include <vector>

namespace bus_fuzzer {

// One channel, and how to make every kind of packet for the type it carries.
struct ChannelContract {
    const char* channel;
    const char* type;
    Made (*make)(Kind, Random&, const Settings&);
};

inline const std::vector<ChannelContract>& bus_contract() {
    static const std::vector<ChannelContract> channels = {
        {"DIDDY_RAW_MAG", "raw_magnetometer_t", &make_packet<diddy::raw_magnetometer_t>},
        {"DIDDY_RAW_ACCEL", "raw_accelerometer_t", &make_packet<diddy::raw_accelerometer_t>},
        {"DIDDY_RAW_RANGE", "raw_range_t", &make_packet<diddy::raw_range_t>},
        {"DIDDY_MEASUREMENT", "measurement_t", &make_packet<diddy::measurement_t>},
        {"DIDDY_DB_COMMIT", "db_commit_t", &make_packet<diddy::db_commit_t>},
        {"DIDDY_COMMAND", "command_t", &make_packet<diddy::command_t>},
        {"DIDDY_PHYSICAL_STATE", "physical_state_t", &make_packet<diddy::physical_state_t>},
        {"DIDDY_ROUTE", "route_t", &make_packet<diddy::route_t>},
        {"DIDDY_COSTMAP", "costmap_t", &make_packet<diddy::costmap_t>},
        {"DIDDY_ENGINE_POWER", "engine_power_t", &make_packet<diddy::engine_power_t>},
        {"DIDDY_GROUND_TRUTH", "ground_truth_t", &make_packet<diddy::ground_truth_t>},
        {"DIDDY_CLOCK", "sim_clock_t", &make_packet<diddy::sim_clock_t>},
        {"DIDDY_BATTERY", "battery_t", &make_packet<diddy::battery_t>},
        {"DIDDY_HOST_STATUS", "host_status_t", &make_packet<diddy::host_status_t>},
        {"DIDDY_HOST_REQUEST", "host_request_t", &make_packet<diddy::host_request_t>},
        {"DIDDY_HOST_REPLY", "host_reply_t", &make_packet<diddy::host_reply_t>},
        {"DIDDY_COMMAND_REPLY", "command_reply_t", &make_packet<diddy::command_reply_t>},
        {"DIDDY_DBWRITER_STATUS", "dbwriter_status_t", &make_packet<diddy::dbwriter_status_t>},
        {"DIDDY_HW_STATUS", "hw_status_t", &make_packet<diddy::hw_status_t>},
        {"DIDDY_SIM_OBSTACLE", "sim_obstacle_t", &make_packet<diddy::sim_obstacle_t>},
        {"DIDDY_SIM_WORLD", "sim_world_t", &make_packet<diddy::sim_world_t>},
        {"DIDDY_TRAFFIC_REQUEST", "traffic_request_t", &make_packet<diddy::traffic_request_t>},
        {"DIDDY_TRAFFIC_REPLY", "traffic_reply_t", &make_packet<diddy::traffic_reply_t>},
        {"DIDDY_TRAFFIC_STATUS", "traffic_status_t", &make_packet<diddy::traffic_status_t>},
        {"DIDDY_TASK_REQUEST", "task_request_t", &make_packet<diddy::task_request_t>},
        {"DIDDY_TASK_REPLY", "task_reply_t", &make_packet<diddy::task_reply_t>},
        {"DIDDY_TASK_EVENT", "task_event_t", &make_packet<diddy::task_event_t>},
        {"DIDDY_DISPATCHER_STATUS", "dispatcher_status_t", &make_packet<diddy::dispatcher_status_t>},
        // A named robot's (docs/bus-contract.md, "Robots"): what a robot of another name, or
        // the robot with no name, must shrug off as not its own.
        {"DIDDY_ENGINE_POWER/r1", "engine_power_t", &make_packet<diddy::engine_power_t>},
        {"DIDDY_COMMAND/r1", "command_t", &make_packet<diddy::command_t>},
        {"DIDDY_TRAFFIC/r1", "traffic_grant_t", &make_packet<diddy::traffic_grant_t>},
        {"DIDDY_PHYSICAL_STATE/r1", "physical_state_t", &make_packet<diddy::physical_state_t>},
    };
    return channels;
}

}  // namespace bus_fuzzer
