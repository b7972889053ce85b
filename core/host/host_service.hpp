#pragma once
// The host on the bus: answers DIDDY_HOST_REQUEST on DIDDY_HOST_REPLY, publishes
// DIDDY_HOST_STATUS at 1 Hz and on every change, and runs every life-cycle step on its
// one control thread, so requests, failures and shutdown never race each other.

#include "bus.hpp"
#include "component_host.hpp"
#include "executor.hpp"
#include "sim_clock.hpp"
#include "wall_clock.hpp"

#include <diddy/channels.hpp>
#include <diddy/host_request_t.hpp>

#include <condition_variable>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>

namespace diddy::host {

namespace channel = diddy::channel;

struct HostServiceSettings {
    std::string name;                           // unique on the bus
    std::chrono::milliseconds heartbeat{1000};
    bool sim_time = false;                      // components read DIDDY_CLOCK's time, not the wall clock
    ComponentHostSettings components;           // host_name is set from name
};

class HostService {
public:
    HostService(Bus& bus, HostServiceSettings settings);
    ~HostService();

    // Runs `work` on the control thread and waits for it.
    void run_on_control_thread(std::function<void()> work);
    Reply install(const std::string& name, const std::filesystem::path& path);
    // Stops every component, last started first; the service then ignores requests.
    void shut_down();

    const std::string& name() const { return settings_.name; }
    uint64_t malformed_requests() const { return malformed_requests_; }

private:
    void handle_request(const diddy::host_request_t& request);
    Reply perform(const diddy::host_request_t& request);
    void publish_status();

    Bus& bus_;
    HostServiceSettings settings_;
    std::unique_ptr<Clock> clock_;
    Executor control_;
    std::unique_ptr<ComponentHost> components_;
    Bus::SubscriptionId request_subscription_ = 0;
    Bus::SubscriptionId status_subscription_ = 0;
    std::atomic<bool> name_clash_reported_{false};
    std::atomic<uint64_t> malformed_requests_{0};
    bool shut_down_ = false;  // control thread only
};

}  // namespace diddy::host
