#include "lockstep_gate.hpp"

namespace diddy::simulator {

void LockstepGate::await(int64_t utime, SteadyTime since) {
    awaited_utime_ = utime;
    since_ = since;
}

bool LockstepGate::offer(int64_t power_utime) {
    if (awaited_utime_ && *awaited_utime_ == power_utime) {
        awaited_utime_.reset();
        return true;
    }
    ++ignored_powers_;
    return false;
}

bool LockstepGate::expire(SteadyTime now) {
    if (!awaited_utime_ || now - since_ < timeout_) {
        return false;
    }
    awaited_utime_.reset();
    ++timeouts_;
    return true;
}

}  // namespace diddy::simulator
