#pragma once
// The benchmark's side of the host protocol, on diddy-ctl's HostClient: wait for hosts to
// be ready, install and stop components, time reloads.
//
// Its Bus is one more LCM socket in the multicast group: it wakes for every message of
// the scenario. The hop scenarios therefore drop it once the sender runs, so that only
// the hosts under test are on the bus while latency is measured.

#include "bus.hpp"
#include "host_client.hpp"

#include <chrono>
#include <string>
#include <vector>

namespace diddy::bench {

class HostControl {
public:
    explicit HostControl(const std::string& lcm_url);
    ~HostControl();  // stops the receive thread before the client it calls goes

    // Waits until `host` answers and reports each of `components` ACTIVE. Throws BenchError
    // naming what it saw last, e.g. a component that went FAILED and why.
    void wait_until_active(const std::string& host, const std::vector<std::string>& components,
                           std::chrono::milliseconds timeout = std::chrono::milliseconds(15000));

    // Sends one request and returns the host's reply; throws BenchError when none came or
    // the host refused.
    diddy::host_reply_t request(const std::string& host, const std::string& verb, const std::string& component,
                                const std::string& path = "",
                                std::chrono::milliseconds timeout = std::chrono::milliseconds(10000));

    // Its bus, for scenarios that also publish or watch the robot's channels.
    runtime::Bus& bus() { return bus_; }

private:
    runtime::Bus bus_;
    host_client::HostClient client_;
};

}  // namespace diddy::bench
