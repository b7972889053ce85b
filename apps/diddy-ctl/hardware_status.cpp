#include "hardware_status.hpp"

#include <diddy/channels.hpp>

#include <fmt/format.h>

namespace diddy::ctl {
namespace {

bool is_driver(const component_status_t& component) { return component.path.find("/hw/") != std::string::npos; }

std::string board_id(const hw_status_t& status) {
    return status.board_id < 0 ? std::string("not read") : fmt::format("0x{:02X}", status.board_id);
}

// The sensor boards: the XLoBorg (its chips' WHO_AM_I, no board ID) and the UltraBorg.
bool is_motor_board(const hw_status_t& status) { return status.device != "XLoBorg" && status.device != "UltraBorg"; }
bool has_board_id(const hw_status_t& status) { return status.device != "XLoBorg"; }

}  // namespace

HardwareWatch::HardwareWatch(runtime::Bus& bus) : bus_(bus) {
    // Every robot's drivers: an instance name is unique in its host, whichever robot it serves.
    subscription_ = bus_.subscribe_family<hw_status_t>(channel::hw_status, [this](const std::string&,
                                                                                  const hw_status_t& status) {
        std::lock_guard lock(mutex_);
        statuses_[status.instance] = status;
        heard_.notify_all();
    });
}

HardwareWatch::~HardwareWatch() { bus_.unsubscribe(subscription_); }

HardwareStatuses HardwareWatch::wait_for(const host_client::BusDirectory& directory, std::chrono::milliseconds timeout) {
    std::vector<std::string> drivers;
    for (const auto& [name, host] : directory.hosts) {
        for (const auto& component : host.components) {
            if (is_driver(component) && component.state == component_status_t::ACTIVE) drivers.push_back(component.name);
        }
    }
    std::unique_lock lock(mutex_);
    heard_.wait_for(lock, timeout, [&] {
        for (const auto& driver : drivers) {
            if (!statuses_.count(driver)) return false;
        }
        return true;
    });
    return statuses_;
}

std::string hardware_line(const hw_status_t& status) {
    std::string line = fmt::format("{} {} on {}", status.device, status.addresses, status.bus);
    if (has_board_id(status)) line += ", board ID " + board_id(status);
    if (is_motor_board(status)) line += status.failsafe_on ? ", failsafe on" : ", failsafe OFF";
    if (!status.connected) line += ", not answering";
    if (!status.last_error.empty()) line += ", last error: " + status.last_error;
    return line;
}

void print_hardware(std::ostream& out, const hw_status_t& status, const std::string& indent) {
    out << indent << "device:  " << status.device << "\n"
        << indent << "bus: " << status.bus << ", address: " << status.addresses
        << (has_board_id(status) ? ", board ID: " + board_id(status) : std::string(", WHO_AM_I checked")) << "\n"
        << indent << "answering: " << (status.connected ? "yes" : "no") << ", I/O errors: " << status.io_errors
        << ", set up again: " << status.recoveries << ", board resets: " << status.board_resets << "\n"
        << indent << "last error: " << (status.last_error.empty() ? "none" : status.last_error) << "\n"
        << indent << "i2c: " << status.i2c_transactions << " transactions, " << status.i2c_bytes << " bytes\n";
    if (is_motor_board(status)) {
        out << indent << "failsafe: " << (status.failsafe_on ? "on" : "OFF") << "\n"
            << indent << fmt::format("motors: 1 at {:+.2f}, 2 at {:+.2f}", status.motor1, status.motor2) << "\n"
            << indent << "deadman: " << (status.deadman_tripped ? "tripped" : "fed")
            << ", deadman trips: " << status.deadman_trips << "\n"
            << indent << "battery: "
            << (status.battery_volts < 0 ? std::string("no monitor on this board") : fmt::format("{:.1f} V", status.battery_volts))
            << "\n"
            << indent << "faults: " << (status.faults.empty() ? "none" : status.faults) << "\n";
    } else if (status.device == "XLoBorg") {
        out << indent << "samples: " << status.samples << fmt::format(", die temperature {:.0f} °C", status.temperature_c)
            << "\n";
    } else {
        out << indent << "readings: " << status.samples << "\n";
    }
}

}  // namespace diddy::ctl
