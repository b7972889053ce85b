#pragma once
// A component's status (component_status_t, docs/bus-contract.md) as JSON, the same for
// `diddy-ctl list --json` and the control panel's page: its state by name, its times named
// by their clock (`since_wall_utime`: the wall clock, also with sim time on).

#include <diddy/channel_refusals_t.hpp>
#include <diddy/component_status_t.hpp>

#include <nlohmann/json.hpp>

#include <vector>

namespace diddy::host_client {

// {"name", "path", "version", "state", "error", "problem", "warning", "since_wall_utime",
//  "refused", "isolated", "child_pid", "restarts", "dropped"}
nlohmann::json component_json(const component_status_t& component);
// [{"channel", "malformed", "implausible", "last"}, ...]
nlohmann::json refusals_json(const std::vector<channel_refusals_t>& refusals);

}  // namespace diddy::host_client
