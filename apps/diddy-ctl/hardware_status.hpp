#pragma once
// The hardware drivers' own status (DIDDY_HW_STATUS) beside their hosts' for diddy-ctl list
// and status: the bus, the addresses, the board ID, the last error; for a motor board the
// failsafe, the battery, the faults and the deadman's trips.
//
// A driver publishes it once a second, so a list waits up to a little more than that for the
// drivers it has found (those loaded from a hw/ folder) to be heard.

#include "bus.hpp"
#include "host_client.hpp"

#include <diddy/hw_status_t.hpp>

#include <chrono>
#include <condition_variable>
#include <map>
#include <mutex>
#include <ostream>
#include <string>

namespace diddy::ctl {

using HardwareStatuses = std::map<std::string, hw_status_t>;  // by instance name

class HardwareWatch {
public:
    explicit HardwareWatch(runtime::Bus& bus);  // listens from now on
    ~HardwareWatch();
    HardwareWatch(const HardwareWatch&) = delete;
    HardwareWatch& operator=(const HardwareWatch&) = delete;

    // Waits until every driver of `directory` has been heard, or `timeout`.
    HardwareStatuses wait_for(const host_client::BusDirectory& directory, std::chrono::milliseconds timeout);

private:
    runtime::Bus& bus_;
    runtime::Bus::SubscriptionId subscription_ = 0;
    std::mutex mutex_;
    std::condition_variable heard_;
    HardwareStatuses statuses_;
};

// One line for diddy-ctl list: "fake:robot 0x15, board ID 0x15, failsafe on, last error: ...".
std::string hardware_line(const hw_status_t& status);
// Every field, for diddy-ctl status, each line starting with indent.
void print_hardware(std::ostream& out, const hw_status_t& status, const std::string& indent);

}  // namespace diddy::ctl
