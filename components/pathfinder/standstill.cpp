#include "standstill.hpp"

#include <cmath>

namespace diddy::pathfinder {

bool Standstill::observe(MovementState decided, const Sample& group) {
    const bool engines_off = decided == MovementState::breaking || decided == MovementState::stopped;
    if (!engines_off) {
        quiet_since_utime_.reset();
        return false;
    }
    if (!group.acceleration_x_mps2) {
        return false;  // a group without acceleration says nothing either way
    }
    if (std::abs(*group.acceleration_x_mps2) > settings_.still_acceleration_mps2) {
        quiet_since_utime_.reset();
        return false;
    }
    // (A group older than the quiet time began: the clock went back, a new run.)
    if (!quiet_since_utime_ || group.utime < *quiet_since_utime_) quiet_since_utime_ = group.utime;
    return group.utime - *quiet_since_utime_ >= settings_.still_after_us;
}

}  // namespace diddy::pathfinder
