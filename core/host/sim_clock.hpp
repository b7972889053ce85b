#pragma once
// Sim time: the clock every component reads when the simulator owns time. It follows
// DIDDY_CLOCK, which the simulator publishes at every step; 0 until the first tick.
//
// A tick is believed only when it is plausible (runtime::TimeFollower): the first time once
// three ticks in a row agree, so one forged packet before the simulator starts cannot set
// it; later a forged tick of 2^63-1 is refused and counted on the bus's refusals, not
// obeyed for good. Listeners
// hear every advance, one call at a time, on the thread that delivers the tick (the bus's, or
// with in-host delivery the simulator's): the components' simulated timers run from it.

#include "bus.hpp"
#include "time_follower.hpp"

#include "diddy/clock.hpp"

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>

namespace diddy::host {

class SimClock final : public Clock {
public:
    using Listener = std::function<void(int64_t utime)>;
    using ListenerId = uint64_t;

    explicit SimClock(runtime::Bus& bus, runtime::TimeFollowerSettings plausibility = {});
    ~SimClock() override;
    SimClock(const SimClock&) = delete;
    SimClock& operator=(const SimClock&) = delete;

    int64_t now_utime() const override { return now_utime_.load(std::memory_order_acquire); }
    bool simulated() const override { return true; }

    // Called with the new time after every advance. After remove_listener() returns, the
    // listener is not running and will not be called again.
    ListenerId add_listener(Listener listener);
    void remove_listener(ListenerId id);

private:
    void on_tick(int64_t utime);

    runtime::Bus& bus_;
    runtime::TimeFollower follower_;  // bus thread only
    std::atomic<int64_t> now_utime_{0};
    std::mutex listeners_mutex_;      // held while listeners run
    std::map<ListenerId, Listener> listeners_;
    ListenerId next_listener_ = 1;
    runtime::Bus::SubscriptionId subscription_;
};

}  // namespace diddy::host
