#include "adaptation_command.hpp"

#include "output.hpp"

#include <diddy/adaptation_status_t.hpp>
#include <diddy/channels.hpp>
#include <diddy/robot_name.hpp>

#include <nlohmann/json.hpp>

#include <condition_variable>
#include <cstdio>
#include <iostream>
#include <map>
#include <mutex>

namespace diddy::ctl {
namespace {

std::string seconds(int64_t utime) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3f s", static_cast<double>(utime) / 1e6);
    return text;
}

nlohmann::json to_json(const adaptation_status_t& status) {
    nlohmann::json rules = nlohmann::json::array();
    for (const auto& rule : status.rules) {
        rules.push_back({{"rule", rule.rule}, {"state", rule.state}, {"since_utime", rule.since_utime},
                         {"fired", rule.fired}, {"detail", rule.detail}});
    }
    nlohmann::json recent = nlohmann::json::array();
    for (const auto& event : status.recent) {
        recent.push_back({{"utime", event.utime}, {"rule", event.rule}, {"observed", event.observed},
                          {"action", event.action}, {"ok", event.ok}, {"message", event.message}});
    }
    return {{"instance", status.instance}, {"host", status.host}, {"utime", status.utime}, {"mode", status.mode},
            {"dry_run", status.dry_run}, {"busy", status.busy}, {"problem", status.problem},
            {"rules", rules}, {"recent", recent}};
}

void print(const adaptation_status_t& status) {
    std::cout << status.instance << "@" << (status.host.empty() ? "?" : status.host) << "  mode "
              << (status.mode.empty() ? "(none)" : status.mode) << (status.dry_run ? "  DRY RUN: sends nothing" : "")
              << (status.busy ? "  (actions under way)" : "") << "  at " << seconds(status.utime) << "\n";
    if (!status.problem.empty()) std::cout << "  problem: " << status.problem << "\n";
    if (status.rules.empty()) {
        std::cout << "  no rules configured (idle): add [[" << status.instance << ".rule]] tables to its host's "
                  << "config (docs/adaptation.md)\n";
    }
    for (const auto& rule : status.rules) {
        std::cout << "  rule " << rule.rule << ": " << rule.state;
        if (rule.state != "armed" || rule.since_utime != 0) std::cout << " since " << seconds(rule.since_utime);
        std::cout << ", fired " << rule.fired << "x; " << rule.detail << "\n";
    }
    if (!status.recent.empty()) std::cout << "  last decisions:\n";
    for (const auto& event : status.recent) {
        std::cout << "    " << seconds(event.utime) << "  " << event.rule << ": " << event.observed << " -> "
                  << event.action << ": " << (event.ok ? "" : "FAILED: ") << event.message << "\n";
    }
}

}  // namespace

int show_adaptation(runtime::Bus& bus, const std::string& robot, std::chrono::milliseconds timeout, bool json) {
    std::mutex mutex;
    std::condition_variable arrived;
    std::map<std::string, adaptation_status_t> statuses;  // by instance@host
    // Every robot's, unless one is named.
    const std::string heard_on = channel::for_robot(channel::adaptation_status, robot);
    const auto id = bus.subscribe_family<adaptation_status_t>(
        channel::adaptation_status, [&](const std::string& from, const adaptation_status_t& status) {
            if (!robot.empty() && from != heard_on) return;
            std::lock_guard lock(mutex);
            statuses[status.instance + "@" + status.host] = status;
            arrived.notify_all();
        });
    {
        // It reports once a second: wait for the first, then a little for others.
        std::unique_lock lock(mutex);
        if (arrived.wait_for(lock, timeout, [&] { return !statuses.empty(); })) {
            arrived.wait_for(lock, std::chrono::milliseconds(1100), [] { return false; });
        }
    }
    bus.unsubscribe(id);
    std::lock_guard lock(mutex);
    if (statuses.empty()) {
        std::cerr << "diddy-ctl: no adaptation component reported on " << heard_on << " within "
                  << timeout.count() / 1000.0 << " s; is adaptation.so loaded (diddy-ctl list) and ACTIVE? "
                  << "It reports once a second: raise --timeout above 1\n";
        return 3;
    }
    nlohmann::json all = nlohmann::json::array();
    for (const auto& [name, status] : statuses) {
        if (json) all.push_back(to_json(status));
        else print(status);
    }
    if (json) std::cout << json_text(all) << "\n";
    return 0;
}

}  // namespace diddy::ctl
