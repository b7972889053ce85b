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
//
// Ticks carry their simulator's name (sim_clock_t.sender). With two simulators on the bus
// the clock follows one (FollowedSimulator: the first it believed, until that one falls
// silent), ignores the other, and says so, with the fix: in its log (the first time, then
// every 1000th tick ignored) and in problem(), which the host shows in its status.

#include "bus.hpp"
#include "followed_simulator.hpp"
#include "time_follower.hpp"

#include "diddy/clock.hpp"

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <string>

namespace diddy::host {

class SimClock final : public Clock {
public:
    using Listener = std::function<void(int64_t utime)>;
    using ListenerId = uint64_t;

    explicit SimClock(runtime::Bus& bus, runtime::TimeFollowerSettings plausibility = {},
                      FollowedSimulatorSettings simulators = {});
    ~SimClock() override;
    SimClock(const SimClock&) = delete;
    SimClock& operator=(const SimClock&) = delete;

    int64_t now_utime() const override { return now_utime_.load(std::memory_order_acquire); }
    bool simulated() const override { return true; }

    // Called with the new time after every advance. After remove_listener() returns, the
    // listener is not running and will not be called again.
    ListenerId add_listener(Listener listener);
    void remove_listener(ListenerId id);

    // "" while one simulator publishes DIDDY_CLOCK; with two, which one is followed and the fix.
    std::string problem() const;

private:
    void on_tick(const std::string& sender, int64_t utime);
    // Whether the tick moves the time; state_mutex_ held.
    bool believe(const std::string& sender, int64_t utime);

    runtime::Bus& bus_;
    // Ticks come on the bus's thread and, with in-host delivery, on the simulator's: both at
    // once when two simulators publish.
    mutable std::mutex state_mutex_;
    runtime::TimeFollower follower_;
    FollowedSimulator simulators_;
    std::atomic<int64_t> now_utime_{0};
    std::mutex listeners_mutex_;      // held while listeners run
    std::map<ListenerId, Listener> listeners_;
    ListenerId next_listener_ = 1;
    runtime::Bus::SubscriptionId subscription_;
};

}  // namespace diddy::host
