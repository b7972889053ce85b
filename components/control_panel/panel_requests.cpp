#include "panel_requests.hpp"

#include <diddy/command_t.hpp>
#include <diddy/sim_obstacle_t.hpp>
#include <diddy/task_request_t.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>

namespace diddy::panel {
namespace {

using nlohmann::json;

constexpr std::size_t kMaxText = 256;  // longer than any host name, instance name or path we list

std::string number_text(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", value);
    return text;
}

std::string listed(const std::set<std::string>& names) {
    std::string text;
    for (const auto& name : names) text += (text.empty() ? "" : ", ") + name;
    return text.empty() ? "none" : text;
}

std::optional<json> object_of(const std::string& body, const char* example, std::string& refusal) {
    std::string why;
    try {
        json document = json::parse(body);
        if (document.is_object()) return document;
        why = "a JSON " + std::string(document.type_name());
    } catch (const json::exception& error) {
        why = error.what();  // "[json.exception.parse_error.101] parse error at line 1, ...": the part after "] "
        if (const auto end = why.find("] "); end != std::string::npos) why = why.substr(end + 2);
    }
    refusal = "the request is not a JSON object (" + why + "): send one like " + example;
    return std::nullopt;
}

// A string field, or a refusal: absent counts as "".
std::optional<std::string> text_field(const json& document, const char* key, std::string& refusal) {
    if (!document.contains(key) || document.at(key).is_null()) return std::string();
    const json& value = document.at(key);
    if (!value.is_string()) {
        refusal = std::string(key) + " must be a string, got " + value.dump();
        return std::nullopt;
    }
    std::string text = value.get<std::string>();
    if (text.size() > kMaxText) {
        refusal = std::string(key) + " is " + std::to_string(text.size()) + " characters long: at most " +
                  std::to_string(kMaxText);
        return std::nullopt;
    }
    return text;
}

std::string arena_text(const ArenaBounds& arena) {
    return "x from " + number_text(arena.min_x) + " to " + number_text(arena.max_x) + " m and y from " +
           number_text(arena.min_y) + " to " + number_text(arena.max_y) + " m";
}

}  // namespace

Checked<RouteRequest> check_route_request(const std::string& body, const ArenaBounds& arena) {
    Checked<RouteRequest> checked;
    const auto document = object_of(body, R"({"action": "goto", "x": 2.5, "y": 3.5})", checked.refusal);
    if (!document) return checked;
    const auto action = text_field(*document, "action", checked.refusal);
    if (!action) return checked;
    RouteRequest request;
    if (*action == "goto") {
        request.action = command_t::GOTO;
    } else if (*action == "append") {
        request.action = command_t::APPEND;
    } else if (*action == "cancel") {
        request.action = command_t::CANCEL;
        checked.request = request;
        return checked;
    } else {
        checked.refusal = "action \"" + *action + "\" is not one of goto, append, cancel";
        return checked;
    }
    for (const char* key : {"x", "y"}) {
        if (!document->contains(key) || !document->at(key).is_number()) {
            checked.refusal = std::string(key) + " must be a number of metres (" + arena_text(arena) + "), got " +
                              (document->contains(key) ? document->at(key).dump() : std::string("nothing"));
            return checked;
        }
    }
    // JSON has no NaN and the parser refuses what overflows a double (above): these are finite.
    request.x = document->at("x").get<double>();
    request.y = document->at("y").get<double>();
    if (!arena.contains(request.x, request.y)) {
        checked.refusal = "(" + number_text(request.x) + ", " + number_text(request.y) +
                          ") is outside the arena, " + arena_text(arena) +
                          ": pick a point inside it (the map drawn sets it; without a map, the arena_* keys of [control_panel])";
        return checked;
    }
    checked.request = request;
    return checked;
}

Checked<ObstacleRequest> check_obstacle_request(const std::string& body) {
    Checked<ObstacleRequest> checked;
    const auto document =
        object_of(body, R"({"action": "add", "x_min": 3.0, "y_min": 0.5, "x_max": 3.4, "y_max": 1.5})", checked.refusal);
    if (!document) return checked;
    const auto action = text_field(*document, "action", checked.refusal);
    if (!action) return checked;
    const auto name = text_field(*document, "name", checked.refusal);
    if (!name) return checked;
    ObstacleRequest request;
    request.name = *name;
    if (*action == "clear") {
        request.action = sim_obstacle_t::CLEAR;
    } else if (*action == "remove") {
        request.action = sim_obstacle_t::REMOVE;
        if (request.name.empty()) {
            checked.refusal = "remove needs the obstacle's name (diddy-ctl obstacle list shows them)";
            return checked;
        }
    } else if (*action == "add") {
        request.action = sim_obstacle_t::ADD;
        for (auto [key, field] : {std::pair{"x_min", &request.x_min}, std::pair{"y_min", &request.y_min},
                                  std::pair{"x_max", &request.x_max}, std::pair{"y_max", &request.y_max}}) {
            if (!document->contains(key) || !document->at(key).is_number()) {
                checked.refusal = std::string(key) + " must be a number of metres (the box's corners), got " +
                                  (document->contains(key) ? document->at(key).dump() : std::string("nothing"));
                return checked;
            }
            *field = document->at(key).get<double>();  // finite: JSON has no NaN, the parser refuses overflow
        }
    } else {
        checked.refusal = "action \"" + *action + "\" is not one of add, remove, clear";
        return checked;
    }
    checked.request = request;
    return checked;
}

Checked<TaskRequest> check_task_request(const std::string& body, const std::vector<std::string>& stations) {
    Checked<TaskRequest> checked;
    const auto document =
        object_of(body, R"({"action": "add", "pickup": "dock-1", "dropoff": "shelf-3-high", "deadline_s": 900})",
                  checked.refusal);
    if (!document) return checked;
    const auto action = text_field(*document, "action", checked.refusal);
    if (!action) return checked;
    TaskRequest request;
    if (*action == "cancel") {
        request.action = task_request_t::CANCEL;
        const json* id = document->contains("task_id") ? &document->at("task_id") : nullptr;
        if (!id || !id->is_number_integer() || id->get<int64_t>() <= 0) {
            checked.refusal = "cancel needs task_id, a task's id (a whole number above 0, the task list's ID), got " +
                              (id ? id->dump() : std::string("nothing"));
            return checked;
        }
        request.task_id = id->get<int64_t>();
        checked.request = request;
        return checked;
    }
    if (*action != "add") {
        checked.refusal = "action \"" + *action + "\" is not one of add, cancel";
        return checked;
    }
    request.action = task_request_t::ADD;
    const std::string known = stations.empty() ? std::string("the lane graph's stations")
                                               : "one of " + listed({stations.begin(), stations.end()});
    for (auto [key, field] : {std::pair{"pickup", &request.pickup}, std::pair{"dropoff", &request.dropoff}}) {
        const auto name = text_field(*document, key, checked.refusal);
        if (!name) return checked;
        if (name->empty()) {
            checked.refusal = std::string("no ") + key + " given: name " + known;
            return checked;
        }
        if (!stations.empty() && std::find(stations.begin(), stations.end(), *name) == stations.end()) {
            checked.refusal = std::string(key) + " \"" + *name + "\" is not a station of the lane graph: name " + known;
            return checked;
        }
        *field = *name;
    }
    if (request.pickup == request.dropoff) {
        checked.refusal = "pickup and dropoff are both " + request.pickup + ": a task carries a load to another station";
        return checked;
    }
    if (document->contains("deadline_s") && !document->at("deadline_s").is_null()) {
        const json& deadline = document->at("deadline_s");
        if (!deadline.is_number() || deadline.get<double>() < 0.0) {
            checked.refusal = "deadline_s must be a number of seconds from now, 0 or more (0 or none: no deadline), got " +
                              deadline.dump();
            return checked;
        }
        request.deadline_s = deadline.get<double>();  // finite: JSON has no NaN, the parser refuses overflow
    }
    checked.request = request;
    return checked;
}

Checked<HostRequest> check_host_request(const std::string& body, const BusView& bus) {
    Checked<HostRequest> checked;
    const auto document = object_of(body, R"({"host": "sim", "verb": "stop", "component": "robot"})", checked.refusal);
    if (!document) return checked;
    HostRequest request;
    for (auto [key, field] : {std::pair{"host", &request.host}, std::pair{"verb", &request.verb},
                              std::pair{"component", &request.component}, std::pair{"path", &request.path}}) {
        const auto text = text_field(*document, key, checked.refusal);
        if (!text) return checked;
        *field = *text;
    }
    static const std::set<std::string> verbs{"start", "stop", "reload", "isolate", "uninstall", "install"};
    if (verbs.count(request.verb) == 0) {
        checked.refusal = "verb \"" + request.verb +
                          "\" is not one the host knows: start, stop, reload, isolate, uninstall or install";
        return checked;
    }
    std::set<std::string> hosts;
    for (const auto& [name, components] : bus.components_by_host) hosts.insert(name);
    const auto host = bus.components_by_host.find(request.host);
    if (host == bus.components_by_host.end()) {
        checked.refusal = request.host.empty() ? "no host given: name one of " + listed(hosts)
                                               : "host \"" + request.host + "\" is not on the bus: the hosts heard are " +
                                                     listed(hosts) + " (diddy-ctl list)";
        return checked;
    }
    if (request.verb == "install") {
        if (bus.libraries.count(request.path) == 0) {
            checked.refusal = (request.path.empty() ? std::string("no library given")
                                                    : "\"" + request.path + "\" is not in the install list") +
                              ": pick one of the list (the .so files of the directories the components were loaded from "
                              "and of component_dirs in [control_panel])" +
                              (bus.left_out.empty() ? "" : "; " + bus.left_out);
            return checked;
        }
        checked.request = request;
        return checked;
    }
    if (host->second.count(request.component) == 0) {
        checked.refusal = request.component.empty()
                              ? "no component given: host " + request.host + " has " + listed(host->second)
                              : "host " + request.host + " has no component \"" + request.component + "\": it has " +
                                    listed(host->second);
        return checked;
    }
    if (request.host == bus.own_host && request.component == bus.own_instance) {
        checked.refusal = "the panel cannot " + request.verb + " itself (" + request.component + " in host " +
                          request.host + "): its page would go with it; use diddy-ctl " + request.verb + " " +
                          request.component;
        return checked;
    }
    checked.request = request;
    return checked;
}

}  // namespace diddy::panel
