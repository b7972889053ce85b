#pragma once
// Tells when the robot stands although the estimate says it moves. Dead reckoning only
// integrates: a velocity left over from one sample that came too late for its group (or was
// lost) at the moment the robot stopped stays for ever, since a robot that stands measures no
// deceleration that could take it away. The estimate then drifts, the navigator keeps
// BREAKING, and the robot never turns towards its next waypoint.
//
// So: while the engines are off (the pathfinder decided BREAKING or STOPPED) and the measured
// acceleration stays within +-still_acceleration_mps2 for still_after_us of sample time, the
// robot stands. Not sooner: a robot told to brake at full speed measures no acceleration
// either until the command has reached it.

#include "movement_state.hpp"
#include "sample.hpp"

#include <cstdint>
#include <optional>

namespace diddy::pathfinder {

struct StandstillSettings {
    double still_acceleration_mps2 = 0.01;
    int64_t still_after_us = 500'000;
};

class Standstill {
public:
    explicit Standstill(const StandstillSettings& settings) : settings_(settings) {}

    // `decided`: what the pathfinder told the robot before this group. True when the robot
    // stands now.
    bool observe(MovementState decided, const Sample& group);

    // For a reload: since when nothing was measured with the engines off.
    std::optional<int64_t> quiet_since_utime() const { return quiet_since_utime_; }
    void restore(std::optional<int64_t> quiet_since_utime) { quiet_since_utime_ = quiet_since_utime; }

private:
    StandstillSettings settings_;
    std::optional<int64_t> quiet_since_utime_;  // engines off and no acceleration since then
};

}  // namespace diddy::pathfinder
