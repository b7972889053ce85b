#pragma once
// Lockstep: after publishing a step, the simulator waits before the next. For the engine power
// computed from the step's samples, which carries their utime (a causal timestamp), when they
// were all published; and, when the host can tell (Context::when_settled), for everything the
// step set off in the host to be handled, so that the next step never races the last, also
// when a sample was dropped and no power answers it. Powers with any other utime are ignored,
// so the trajectory does not depend on how late an answer comes; a wait that lasts the
// timeout ends anyway and is counted. With several robots in the world, the step waits for the
// power of each robot whose samples were all published.

#include <chrono>
#include <cstdint>
#include <optional>
#include <vector>

namespace diddy::simulator {

class LockstepGate {
public:
    using SteadyTime = std::chrono::steady_clock::time_point;

    explicit LockstepGate(std::chrono::microseconds timeout) : timeout_(timeout) {}

    // Start waiting after the step stamped utime: for its power when `power_due`, and for the
    // host to settle when `settle`.
    void await(int64_t utime, bool power_due, bool settle, SteadyTime since) {
        await(utime, std::vector<bool>{power_due}, settle, since);
    }
    // The same for a world of robots: for the power of each robot i with power_due[i].
    void await(int64_t utime, const std::vector<bool>& power_due, bool settle, SteadyTime since);
    bool waiting() const { return awaiting_power() || settling_for_.has_value(); }
    std::optional<int64_t> awaited_utime() const { return awaiting_power() ? awaited_power_ : settling_for_; }
    bool awaiting_power() const { return powers_due_ > 0; }
    // Whether robot i's power is still awaited.
    bool awaiting_power_of(std::size_t robot) const { return robot < due_.size() && due_[robot]; }

    // True when power_utime is the awaited one of `robot` (that part of the wait is over).
    // Otherwise the power is ignored.
    bool offer(int64_t power_utime) { return offer(0, power_utime); }
    bool offer(std::size_t robot, int64_t power_utime);
    // The host settled after the step stamped utime; a late call for an older step is ignored.
    void settled(int64_t utime);
    // True when the wait has lasted the timeout by now: the wait is over and counted.
    bool expire(SteadyTime now);

    uint64_t timeouts() const { return timeouts_; }
    uint64_t ignored_powers() const { return ignored_powers_; }

private:
    std::chrono::microseconds timeout_;
    std::optional<int64_t> awaited_power_;  // the utime the due powers must carry
    std::vector<bool> due_;                 // per robot: its power is awaited
    std::size_t powers_due_ = 0;
    std::optional<int64_t> settling_for_;
    SteadyTime since_{};
    uint64_t timeouts_ = 0;
    uint64_t ignored_powers_ = 0;
};

}  // namespace diddy::simulator
