#pragma once
// The channel names of the bus contract (docs/bus-contract.md). Tools and tests rely on
// them: add channels, never rename one. The load names are in load_names.hpp.

namespace diddy::channel {

inline constexpr const char* raw_magnetometer = "DIDDY_RAW_MAG";      // raw_magnetometer_t
inline constexpr const char* raw_accelerometer = "DIDDY_RAW_ACCEL";   // raw_accelerometer_t
inline constexpr const char* raw_range = "DIDDY_RAW_RANGE";         // raw_range_t: one ultrasonic echo time
inline constexpr const char* measurement = "DIDDY_MEASUREMENT";       // measurement_t
inline constexpr const char* db_commit = "DIDDY_DB_COMMIT";           // db_commit_t
inline constexpr const char* dbwriter_status = "DIDDY_DBWRITER_STATUS"; // dbwriter_status_t
inline constexpr const char* command = "DIDDY_COMMAND";               // command_t
inline constexpr const char* command_reply = "DIDDY_COMMAND_REPLY";   // command_reply_t
inline constexpr const char* physical_state = "DIDDY_PHYSICAL_STATE"; // physical_state_t
inline constexpr const char* route = "DIDDY_ROUTE";                   // route_t: the planned route
inline constexpr const char* costmap = "DIDDY_COSTMAP";               // costmap_t: what the pathfinder plans on
inline constexpr const char* engine_power = "DIDDY_ENGINE_POWER";     // engine_power_t
inline constexpr const char* ground_truth = "DIDDY_GROUND_TRUTH";     // ground_truth_t
inline constexpr const char* clock = "DIDDY_CLOCK";                   // sim_clock_t
inline constexpr const char* battery = "DIDDY_BATTERY";               // battery_t
inline constexpr const char* adaptation = "DIDDY_ADAPTATION";         // adaptation_event_t
inline constexpr const char* adaptation_status = "DIDDY_ADAPTATION_STATUS"; // adaptation_status_t
inline constexpr const char* power_limit = "DIDDY_POWER_LIMIT";       // power_limit_t
inline constexpr const char* host_status = "DIDDY_HOST_STATUS";       // host_status_t
inline constexpr const char* host_request = "DIDDY_HOST_REQUEST";     // host_request_t
inline constexpr const char* host_reply = "DIDDY_HOST_REPLY";         // host_reply_t
inline constexpr const char* hw_status = "DIDDY_HW_STATUS";           // hw_status_t
inline constexpr const char* sim_obstacle = "DIDDY_SIM_OBSTACLE";     // sim_obstacle_t: put or take away a box in the simulated world
inline constexpr const char* sim_world = "DIDDY_SIM_WORLD";           // sim_world_t: the simulated world's map and obstacles
inline constexpr const char* fake_motors = "DIDDY_FAKE_MOTORS";       // fake_motors_t: the fake world's board, for tests
inline constexpr const char* traffic = "DIDDY_TRAFFIC";               // traffic_grant_t: how far a robot may drive (per robot)
inline constexpr const char* traffic_request = "DIDDY_TRAFFIC_REQUEST"; // traffic_request_t: a move for a robot of the fleet
inline constexpr const char* traffic_reply = "DIDDY_TRAFFIC_REPLY";   // traffic_reply_t
inline constexpr const char* traffic_status = "DIDDY_TRAFFIC_STATUS"; // traffic_status_t
inline constexpr const char* task_request = "DIDDY_TASK_REQUEST";     // task_request_t: add or cancel a transport task
inline constexpr const char* task_reply = "DIDDY_TASK_REPLY";         // task_reply_t
inline constexpr const char* task_event = "DIDDY_TASK_EVENT";         // task_event_t: a task's step, for the whiteboard
inline constexpr const char* dispatcher_status = "DIDDY_DISPATCHER_STATUS"; // dispatcher_status_t: the tasks

}  // namespace diddy::channel
