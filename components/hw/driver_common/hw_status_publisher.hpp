#pragma once
// DIDDY_HW_STATUS for one driver: published once a second and whenever what a user would see
// changes (connected, the last error, a deadman trip, the faults), so diddy-ctl status and a
// panel show a failure at once, not up to a second later.

#include <diddy/context.hpp>
#include <diddy/hw_status_t.hpp>

#include <cstdint>

namespace diddy::hw {

class HwStatusPublisher {
public:
    HwStatusPublisher(Context& context, hw_status_t identity);

    // `status` with utime and instance filled in by the caller's fields; published when due
    // or changed.
    void update(hw_status_t status, int64_t now_us);

private:
    static bool differs(const hw_status_t& a, const hw_status_t& b);

    Context& context_;
    hw_status_t last_;
    int64_t last_published_us_ = -1;
};

// A status with the identity fields and the defaults that mean "nothing to say".
hw_status_t hw_status(const std::string& instance, const std::string& device, const std::string& bus,
                      const std::string& addresses);

}  // namespace diddy::hw
