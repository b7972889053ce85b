#include "host_control.hpp"

#include "bench_setup.hpp"

#include <diddy/component_status_t.hpp>

#include <thread>

namespace diddy::bench {

namespace {

const char* state_name(int8_t state) {
    switch (state) {
        case diddy::component_status_t::INSTALLED: return "INSTALLED";
        case diddy::component_status_t::RESOLVED: return "RESOLVED";
        case diddy::component_status_t::STARTING: return "STARTING";
        case diddy::component_status_t::ACTIVE: return "ACTIVE";
        case diddy::component_status_t::STOPPING: return "STOPPING";
        case diddy::component_status_t::UNINSTALLED: return "UNINSTALLED";
        case diddy::component_status_t::FAILED: return "FAILED";
        default: return "UNKNOWN";
    }
}

// "" when every one is ACTIVE, else what is missing.
std::string not_yet_active(const diddy::host_status_t& status, const std::vector<std::string>& components) {
    std::string missing;
    for (const auto& wanted : components) {
        std::string state = "not installed";
        for (const auto& component : status.components) {
            if (component.name == wanted) {
                state = state_name(component.state);
                if (!component.error.empty()) state += " (" + component.error + ")";
            }
        }
        if (state != "ACTIVE") {
            missing += (missing.empty() ? "" : ", ") + wanted + " is " + state;
        }
    }
    return missing;
}

}  // namespace

HostControl::HostControl(const std::string& lcm_url) : bus_(lcm_url), client_(bus_) { bus_.start(); }

HostControl::~HostControl() { bus_.stop(); }

void HostControl::wait_until_active(const std::string& host, const std::vector<std::string>& components,
                                    std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    std::string last_seen = "no answer";
    while (std::chrono::steady_clock::now() < deadline) {
        auto hosts = client_.discover(host, std::chrono::milliseconds(300), std::chrono::milliseconds(0)).hosts;
        auto found = hosts.find(host);
        if (found != hosts.end()) {
            last_seen = not_yet_active(found->second, components);
            if (last_seen.empty()) {
                return;
            }
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    throw BenchError("host " + host + " on " + bus_.url() + " not ready within " +
                     std::to_string(timeout.count() / 1000) + " s: " + last_seen);
}

diddy::host_reply_t HostControl::request(const std::string& host, const std::string& verb,
                                         const std::string& component, const std::string& path,
                                         std::chrono::milliseconds timeout) {
    auto reply = client_.request(host, verb, component, path, timeout);
    if (!reply) {
        throw BenchError(verb + " " + component + ": host " + host + " did not answer within " +
                         std::to_string(timeout.count()) + " ms");
    }
    if (!reply->ok) {
        throw BenchError(verb + " " + component + ": host " + host + " refused: " + reply->message);
    }
    return *reply;
}

}  // namespace diddy::bench
