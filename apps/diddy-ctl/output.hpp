#pragma once
// How diddy-ctl shows hosts, their components and the whiteboard writers: aligned text for
// people, JSON for scripts. Times are labelled: a component's `since` is the wall clock, a
// host's `utime` is its own clock (simulated with sim time on).

#include "hardware_status.hpp"
#include "host_client.hpp"

#include <diddy/host_reply_t.hpp>

#include <nlohmann/json.hpp>

#include <chrono>
#include <ostream>
#include <string>

namespace diddy::ctl {

// An array: one object per host ("kind": "host", with its "components"), then one per
// diddy-dbwriter ("kind": "dbwriter", "components": []). Only `component` when it is not "".
nlohmann::json to_json(const host_client::BusDirectory& directory, const std::string& component);
nlohmann::json to_json(const host_reply_t& reply);
// Indented JSON text. A name or reason from the bus may hold invalid UTF-8: such bytes come
// out as U+FFFD instead of stopping diddy-ctl.
std::string json_text(const nlohmann::json& value);

// One line per component, grouped by host, with what is wrong under it; then the writers.
// "3 s", "0.5 s"
std::string seconds_text(std::chrono::milliseconds duration);
// "diddy-ctl: no diddy host answered on URL within 3 s; is diddy-host running with the same --lcm-url?"
void say_no_host(std::ostream& out, const std::string& host, const std::string& url, std::chrono::milliseconds timeout);

void print_list(std::ostream& out, const host_client::BusDirectory& directory, const HardwareStatuses& hardware = {});
// Every field of each component (or of just `component` when it is not ""), and of each writer.
void print_status(std::ostream& out, const host_client::BusDirectory& directory, const std::string& component,
                  const HardwareStatuses& hardware = {});

}  // namespace diddy::ctl
