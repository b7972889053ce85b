#pragma once
// A component diddy-ctl stops for a while and starts again: when asked, or at the latest when
// this goes out of scope (a failure, an early return), so that what it stopped never stays
// stopped because diddy-ctl gave up half way. It starts only what it stopped itself.

#include "host_client.hpp"

#include <chrono>
#include <string>

namespace diddy::ctl {

class PausedComponent {
public:
    PausedComponent(host_client::HostClient& client, std::string host, std::string name,
                    std::chrono::milliseconds timeout);
    ~PausedComponent();  // resume(); a failure is printed on stderr
    PausedComponent(const PausedComponent&) = delete;
    PausedComponent& operator=(const PausedComponent&) = delete;

    // Asks its host to stop it. "" when it stopped, else why not (with what to do).
    std::string stop();
    // Asks its host to start it again, if stop() stopped it; asks again (up to three times)
    // when no answer comes, and believes the host's status over a lost reply. "" when it runs
    // again (or nothing was stopped), else why not, with the command that starts it.
    std::string resume();

    const std::string& host() const { return host_; }
    const std::string& name() const { return name_; }

private:
    bool active_on_host();

    host_client::HostClient& client_;
    const std::string host_;
    const std::string name_;
    const std::chrono::milliseconds timeout_;
    bool stopped_ = false;
};

}  // namespace diddy::ctl
