#pragma once
// The motor board's deadman, as the simulator models it: once an engine power has come, the
// motors go off when no other came for the timeout (deadman_ms, by default the robot's:
// diddy/motor_deadman.hpp), as the robot's motor driver and its board's comms failsafe turn
// them off. Its clock is the simulator's own, sim time, which the caller passes: a lockstep
// wait for an answer is no time on the robot. Each silence is one trip; the next power drives
// again.

#include <cstdint>
#include <optional>

namespace diddy::simulator {

class Deadman {
public:
    explicit Deadman(int64_t timeout_us) : timeout_us_(timeout_us) {}

    // An engine power drives the robot from sim time `sim_utime` on.
    void power_arrived(int64_t sim_utime);
    // True once per silence, at the first call at or after the timeout: the motors go off now.
    bool expires(int64_t sim_utime);

    bool tripped() const { return tripped_; }
    uint64_t trips() const { return trips_; }
    int64_t timeout_us() const { return timeout_us_; }

private:
    int64_t timeout_us_;
    std::optional<int64_t> last_power_utime_;  // none before the first power: nothing to stop
    bool tripped_ = false;
    uint64_t trips_ = 0;
};

}  // namespace diddy::simulator
