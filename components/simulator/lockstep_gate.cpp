#include "lockstep_gate.hpp"

#include <algorithm>

namespace diddy::simulator {

void LockstepGate::await(int64_t utime, const std::vector<bool>& power_due, bool settle, SteadyTime since) {
    due_ = power_due;
    powers_due_ = static_cast<std::size_t>(std::count(due_.begin(), due_.end(), true));
    awaited_power_.reset();
    settling_for_.reset();
    if (powers_due_ > 0) awaited_power_ = utime;
    if (settle) settling_for_ = utime;
    since_ = since;
}

bool LockstepGate::offer(std::size_t robot, int64_t power_utime) {
    if (awaiting_power_of(robot) && *awaited_power_ == power_utime) {
        due_[robot] = false;
        if (--powers_due_ == 0) awaited_power_.reset();
        return true;
    }
    ++ignored_powers_;
    return false;
}

void LockstepGate::settled(int64_t utime) {
    if (settling_for_ && *settling_for_ == utime) settling_for_.reset();
}

bool LockstepGate::expire(SteadyTime now) {
    if (!waiting() || now - since_ < timeout_) {
        return false;
    }
    std::fill(due_.begin(), due_.end(), false);
    powers_due_ = 0;
    awaited_power_.reset();
    settling_for_.reset();
    ++timeouts_;
    return true;
}

}  // namespace diddy::simulator
