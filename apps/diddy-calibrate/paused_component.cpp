#include "paused_component.hpp"

#include "program_name.hpp"

#include <diddy/component_status_t.hpp>

#include <fmt/format.h>

#include <iostream>

namespace diddy::ctl {

PausedComponent::PausedComponent(host_client::HostClient& client, std::string host, std::string name,
                                 std::chrono::milliseconds timeout)
    : client_(client), host_(std::move(host)), name_(std::move(name)), timeout_(timeout) {}

PausedComponent::~PausedComponent() {
    if (const std::string failed = resume(); !failed.empty()) std::cerr << program_name() << ": " << failed << "\n";
}

std::string PausedComponent::stop() {
    const auto reply = client_.request(host_, "stop", name_, "", timeout_);
    if (!reply) {
        // The stop may have happened and only its reply been lost: then it must start again.
        stopped_ = !active_on_host();
        return "host '" + host_ + "' did not answer the stop of " + name_ + " within " +
               fmt::format("{:g}", timeout_.count() / 1000.0) + " s; raise --timeout, or check `diddy-ctl list`";
    }
    if (!reply->ok) return "host '" + host_ + "' refused to stop " + name_ + ": " + reply->message;
    stopped_ = true;
    return "";
}

std::string PausedComponent::resume() {
    if (!stopped_) return "";
    std::string last = "no answer within " + fmt::format("{:g}", timeout_.count() / 1000.0) + " s";
    for (int attempt = 0; attempt < 3; ++attempt) {
        const auto reply = client_.request(host_, "start", name_, "", timeout_);
        if (reply && reply->ok) {
            stopped_ = false;
            return "";
        }
        if (reply) last = reply->message;
        if (active_on_host()) {  // a lost reply, or started meanwhile by someone else
            stopped_ = false;
            return "";
        }
    }
    stopped_ = false;  // said once
    return "could not start " + name_ + " on host '" + host_ + "' again (" + last + "); start it with `diddy-ctl --host " +
           host_ + " start " + name_ + "`";
}

bool PausedComponent::active_on_host() {
    const auto found = client_.discover(host_, timeout_, std::chrono::milliseconds(0));
    const auto host = found.hosts.find(host_);
    if (host == found.hosts.end()) return false;
    for (const auto& component : host->second.components) {
        if (component.name == name_) return component.state == component_status_t::ACTIVE;
    }
    return false;
}

}  // namespace diddy::ctl
