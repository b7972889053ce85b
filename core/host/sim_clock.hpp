#pragma once
// Sim time: the clock every component reads when the simulator owns time. It follows
// DIDDY_CLOCK, which the simulator publishes at every step; 0 until the first tick.

#include "bus.hpp"

#include "diddy/clock.hpp"

#include <atomic>

namespace diddy::host {

class SimClock final : public Clock {
public:
    explicit SimClock(Bus& bus);
    ~SimClock() override;
    SimClock(const SimClock&) = delete;
    SimClock& operator=(const SimClock&) = delete;

    int64_t now_utime() const override { return now_utime_.load(std::memory_order_acquire); }
    bool simulated() const override { return true; }

private:
    Bus& bus_;
    Bus::SubscriptionId subscription_;
    std::atomic<int64_t> now_utime_{0};
};

}  // namespace diddy::host
