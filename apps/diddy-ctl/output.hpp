#pragma once
// How diddy-ctl shows hosts and components: aligned text for people, JSON for scripts.

#include <diddy/host_reply_t.hpp>
#include <diddy/host_status_t.hpp>

#include <nlohmann/json.hpp>

#include <map>
#include <ostream>
#include <string>

namespace diddy::ctl {

const char* state_name(int8_t state);

nlohmann::json to_json(const diddy::host_status_t& host);
nlohmann::json to_json(const diddy::host_reply_t& reply);

// One line per component, grouped by host.
void print_list(std::ostream& out, const std::map<std::string, diddy::host_status_t>& hosts);
// Every field of each component, or of just `component` when it is not "".
void print_status(std::ostream& out, const std::map<std::string, diddy::host_status_t>& hosts,
                  const std::string& component);

}  // namespace diddy::ctl
