#pragma once
// When a driver tries its device again after an I/O error: first after first_us, then after
// twice as long each time it fails again, up to max_us; a success starts the count afresh.
// The motor driver and the XLoBorg driver both retry so.

#include <algorithm>
#include <cstdint>

namespace diddy::hw {

class RetryBackoff {
public:
    RetryBackoff(int64_t first_us, int64_t max_us) : first_us_(first_us), max_us_(max_us) {}

    // A failure at now_us: the next try waits one delay longer than the last.
    void failed(int64_t now_us) {
        delay_us_ = delay_us_ == 0 ? first_us_ : std::min(delay_us_ * 2, max_us_);
        retry_at_us_ = now_us + delay_us_;
    }
    void succeeded() { delay_us_ = 0; }
    bool due(int64_t now_us) const { return now_us >= retry_at_us_; }
    // The wait before the next try: 0 after a success.
    int64_t delay_us() const { return delay_us_; }

private:
    const int64_t first_us_;
    const int64_t max_us_;
    int64_t delay_us_ = 0;
    int64_t retry_at_us_ = 0;
};

}  // namespace diddy::hw
