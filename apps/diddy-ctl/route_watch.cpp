#include "route_watch.hpp"

#include "exit_codes.hpp"

#include <diddy/component_states.hpp>

#include <optional>

namespace diddy::ctl {

namespace {

// "RESOLVED (stopped) in host sim", "FAILED in host sim: why", "no longer on host sim".
std::string state_text(const std::optional<component_status_t>& component, const std::string& host) {
    if (!component) return "no longer on host " + host + " (uninstalled)";
    std::string text = component_state_name(component->state);
    if (component->state == component_status_t::RESOLVED || component->state == component_status_t::INSTALLED) {
        text += " (stopped)";
    }
    text += " in host " + host;
    if (!component->error.empty()) text += ": " + component->error;
    return text;
}

std::optional<component_status_t> component_in(const host_status_t& host, const std::string& name) {
    for (const auto& component : host.components) {
        if (component.name == name) return component;
    }
    return std::nullopt;
}

bool active(const std::optional<component_status_t>& component) {
    return component && component->state == component_status_t::ACTIVE;
}

}  // namespace

std::string why_not_driven(const host_client::BusDirectory& directory, const std::string& robot_name) {
    std::vector<FoundInstance> robots = find_instances(directory, "robot.so", "");
    std::erase_if(robots, [&](const FoundInstance& robot) { return robot.status.robot != robot_name; });
    if (robots.empty()) {
        const std::string whose = robot_name.empty() ? "" : " for robot " + robot_name;
        return "no robot component (robot.so)" + whose + " runs on any host (hosts: " + host_list(directory) +
               "): nothing turns the pathfinder's physical state into engine power; install it: diddy-ctl "
               "install robot.so";
    }
    std::string why;
    for (const auto& robot : robots) {
        if (robot.status.state == component_status_t::ACTIVE) return "";
        why += (why.empty() ? "" : "; ") + std::string("the robot component '") + robot.status.name + "' is " +
               state_text(robot.status, robot.host) + ": nothing drives the motors; start it: diddy-ctl " +
               (robots.size() > 1 ? "--host " + robot.host + " " : "") + "start " + robot.status.name;
    }
    return why;
}

Verdict judge_host(host_client::HostClient& client, const std::string& host, const RouteDrivers& drivers,
                   std::chrono::milliseconds timeout, const std::string& what) {
    const auto stable = client.discover(host, timeout, std::chrono::milliseconds(0));
    const auto found = stable.hosts.find(host);
    for (const auto& pathfinder : drivers.pathfinders) {
        if (pathfinder.host != host) continue;
        if (found == stable.hosts.end()) {
            return {kPathfinderGone,
                    "the host " + host + " of the pathfinder '" + pathfinder.status.name +
                    "' went away (no status for 3 s, and no answer to a list) while the robot drove to " + what +
                    "; diddy-ctl list shows what runs"};
        }
        const auto now = component_in(found->second, pathfinder.status.name);
        if (!active(now)) {
            return {kPathfinderGone,
                    "the pathfinder '" + pathfinder.status.name + "' stopped (" + state_text(now, host) +
                    ") while the robot drove to " + what + "; start it (diddy-ctl start " + pathfinder.status.name +
                    ") and send the goal again"};
        }
    }
    for (const auto& robot : drivers.robots) {
        if (robot.host != host) continue;
        if (found == stable.hosts.end()) {
            return {kNotDriven,
                    "the host " + host + " of the robot component '" + robot.status.name +
                    "' went away while the robot drove to " + what + ": nothing drives the motors"};
        }
        const auto now = component_in(found->second, robot.status.name);
        if (!active(now)) {
            return {kNotDriven,
                    "the robot component '" + robot.status.name + "' stopped (" + state_text(now, host) +
                    ") while the robot drove to " + what + ": nothing drives the motors; start it: diddy-ctl start " +
                  robot.status.name};
        }
    }
    return {};
}

}  // namespace diddy::ctl
