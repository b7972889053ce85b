#pragma once
// What the page may ask: a route command, an obstacle for the simulator, a task for the
// dispatcher, or a host request. Every request is checked here
// before anything goes on the bus: numbers finite and inside the arena, hosts and components
// that are on the bus, verbs the host knows, libraries from the install list. A refusal says
// what was wrong and what to send instead; the page shows it.

#include "arena_bounds.hpp"
#include "host_request.hpp"

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace diddy::panel {

struct RouteRequest {
    int8_t action = 0;  // command_t::GOTO, APPEND or CANCEL
    double x = 0.0;
    double y = 0.0;
};

// A box for the simulator's world (sim_obstacle_t): ADD with its corners and a name ("": the
// simulator names it), REMOVE by name, or CLEAR. Whether the box fits the world (inside the
// map, off the robot, a name not taken) is the simulator's to say: its answer is shown.
struct ObstacleRequest {
    int8_t action = 0;  // sim_obstacle_t::ADD, REMOVE or CLEAR
    std::string name;
    double x_min = 0.0;
    double y_min = 0.0;
    double x_max = 0.0;
    double y_max = 0.0;
};

// A transport task for the dispatcher (task_request_t): ADD with its pickup, dropoff and an
// optional deadline, or CANCEL by id. Whether the stations exist and the deadline can be met is
// the dispatcher's to say; the panel refuses only what it can tell from the lane graph it read.
struct TaskRequest {
    int8_t action = 0;  // task_request_t::ADD or CANCEL
    std::string pickup;
    std::string dropoff;
    double deadline_s = 0.0;  // 0: none
    int64_t task_id = 0;
};

// start, stop, reload, isolate, uninstall or install; never isolated (the host's config
// says where an install runs).
using HostRequest = host_client::HostRequest;

// What the panel knows of the bus when it checks a host request.
struct BusView {
    std::map<std::string, std::set<std::string>> components_by_host;  // every host heard: its instances
    std::set<std::string> libraries;                                  // the install list
    std::string left_out;  // what the install list leaves out and why (library_list.hpp), "" when nothing
    std::string own_host;                                             // the panel's host ("" until heard)
    std::string own_instance;                                         // the panel's instance name
};

template <class Request>
struct Checked {
    std::optional<Request> request;  // set when valid
    std::string refusal;             // why not, and what to do
};

Checked<RouteRequest> check_route_request(const std::string& body, const ArenaBounds& arena);
Checked<ObstacleRequest> check_obstacle_request(const std::string& body);
// stations: the lane graph's (lane_stations.hpp); empty when unknown, and then any name goes.
Checked<TaskRequest> check_task_request(const std::string& body, const std::vector<std::string>& stations);
Checked<HostRequest> check_host_request(const std::string& body, const BusView& bus);

}  // namespace diddy::panel
