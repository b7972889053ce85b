#pragma once
// What the page may ask: a route command, or a host request. Every request is checked here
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

namespace diddy::panel {

struct RouteRequest {
    int8_t action = 0;  // command_t::GOTO, APPEND or CANCEL
    double x = 0.0;
    double y = 0.0;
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
Checked<HostRequest> check_host_request(const std::string& body, const BusView& bus);

}  // namespace diddy::panel
