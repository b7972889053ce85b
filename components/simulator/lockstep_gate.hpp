#pragma once
// Lockstep: after publishing the samples of a step, the simulator waits for the engine power
// computed from them, which carries their utime (a causal timestamp). Powers with any other
// utime are ignored, so the trajectory does not depend on how late an answer comes; a wait
// that lasts the timeout ends anyway and is counted.

#include <chrono>
#include <cstdint>
#include <optional>

namespace diddy::simulator {

class LockstepGate {
public:
    using SteadyTime = std::chrono::steady_clock::time_point;

    explicit LockstepGate(std::chrono::microseconds timeout) : timeout_(timeout) {}

    // Start waiting for the power stamped utime.
    void await(int64_t utime, SteadyTime since);
    bool waiting() const { return awaited_utime_.has_value(); }
    std::optional<int64_t> awaited_utime() const { return awaited_utime_; }

    // True when power_utime is the awaited one: the wait is over. Otherwise the power is ignored.
    bool offer(int64_t power_utime);
    // True when the wait has lasted the timeout by now: the wait is over and counted.
    bool expire(SteadyTime now);

    uint64_t timeouts() const { return timeouts_; }
    uint64_t ignored_powers() const { return ignored_powers_; }

private:
    std::chrono::microseconds timeout_;
    std::optional<int64_t> awaited_utime_;
    SteadyTime since_{};
    uint64_t timeouts_ = 0;
    uint64_t ignored_powers_ = 0;
};

}  // namespace diddy::simulator
