#include "lockstep_gate.hpp"

namespace diddy::simulator {

void LockstepGate::await(int64_t utime, bool power_due, bool settle, SteadyTime since) {
    awaited_power_.reset();
    settling_for_.reset();
    if (power_due) awaited_power_ = utime;
    if (settle) settling_for_ = utime;
    since_ = since;
}

bool LockstepGate::offer(int64_t power_utime) {
    if (awaited_power_ && *awaited_power_ == power_utime) {
        awaited_power_.reset();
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
    awaited_power_.reset();
    settling_for_.reset();
    ++timeouts_;
    return true;
}

}  // namespace diddy::simulator
