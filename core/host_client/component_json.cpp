#include "component_json.hpp"

#include <diddy/component_states.hpp>

namespace diddy::host_client {

nlohmann::json refusals_json(const std::vector<channel_refusals_t>& refusals) {
    nlohmann::json all = nlohmann::json::array();
    for (const auto& refused : refusals) {
        all.push_back({{"channel", refused.channel},
                       {"malformed", refused.malformed},
                       {"implausible", refused.implausible},
                       {"last", refused.last}});
    }
    return all;
}

nlohmann::json component_json(const component_status_t& component) {
    return {{"name", component.name},
            {"path", component.path},
            {"version", component.version},
            {"state", component_state_name(component.state)},
            {"error", component.error},
            {"problem", component.problem},
            {"warning", component.warning},
            {"since_wall_utime", component.since_utime},
            {"refused", refusals_json(component.refused)},
            {"isolated", component.isolated != 0},
            {"child_pid", component.child_pid},
            {"restarts", component.restarts},
            {"dropped", component.dropped},
            {"robot", component.robot}};
}

}  // namespace diddy::host_client
