#include "hw_status_publisher.hpp"

#include <diddy/channels.hpp>

namespace diddy::hw {
namespace {

constexpr int64_t period_us = 1'000'000;

}  // namespace

hw_status_t hw_status(const std::string& instance, const std::string& device, const std::string& bus,
                      const std::string& addresses) {
    hw_status_t status{};
    status.instance = instance;
    status.device = device;
    status.bus = bus;
    status.addresses = addresses;
    status.board_id = -1;
    status.battery_volts = -1.0;
    return status;
}

HwStatusPublisher::HwStatusPublisher(Context& context, hw_status_t identity)
    : context_(context), last_(std::move(identity)) {}

bool HwStatusPublisher::differs(const hw_status_t& a, const hw_status_t& b) {
    return a.connected != b.connected || a.last_error != b.last_error || a.deadman_tripped != b.deadman_tripped ||
           a.faults != b.faults || a.failsafe_on != b.failsafe_on || a.board_resets != b.board_resets;
}

void HwStatusPublisher::update(hw_status_t status, int64_t now_us) {
    const bool due = last_published_us_ < 0 || now_us - last_published_us_ >= period_us || now_us < last_published_us_;
    if (!due && !differs(status, last_)) return;
    status.utime = now_us;
    context_.publish(context_.channel(channel::hw_status), status);
    last_ = std::move(status);
    last_published_us_ = now_us;
}

}  // namespace diddy::hw
