#pragma once
// The safety layer's second half: a robot that stopped short of an echo ahead, nearer than it
// needs to turn in place, backs straight off it before its route is planned again. It reverses
// only over ground it has just driven forward on since its last turn (its footprint covered
// that ground a moment ago), so that without a sensor looking behind it backs into nothing
// but what was placed there since; a sensor looking behind stops it sooner (SafetyStop).
//
//   on a safety stop, standing:  begin(echo ahead, estimate, destination) -> REVERSE or not
//   every group while active:    step(estimate, echo ahead, rear stop)   -> REVERSE or done
//   done:                        the pathfinder plans the route again from where it stands
//
// A destination the robot keeps stopping short of (an echo the costmap does not mark, say a
// wall of the map beside the goal) is backed off from `tries` times, then the robot stays
// stopped and the safety stop says so.

#include "estimate.hpp"
#include "movement_state.hpp"
#include "route.hpp"
#include "safety_stop.hpp"

#include <cstdint>
#include <optional>
#include <string>

namespace diddy::pathfinder {

struct BackOffSettings {
    double back_off_m = 0.10;     // at most this far back; 0: never back off (stop short only)
    double clear_ahead_m = 0.25;  // back off while the echo ahead is nearer than this (from the sensor)
    int tries = 3;                // back-offs towards one destination before the robot stays stopped
    double braking_mps2 = 0.04;   // to stop reversing where the robot, braking, stops at back_off_m
    // A back-off still going after this much sample time ends anyway: a robot held from behind
    // (or an estimate that does not move) would otherwise reverse for ever.
    int64_t longest_us = 10'000'000;
};

// What begin() or step() decided.
struct BackOffStep {
    bool reversing = false;
    std::string message;  // reversing: why; done: how far it went and why it stopped; not begun: why not
};

class BackOff {
public:
    explicit BackOff(const BackOffSettings& settings) : settings_(settings) {}

    // Every processed group, with the movement state the robot was driven with over the
    // interval it ends: keeps how far it drove straight forward since its last turn.
    void track(MovementState driven, const Estimate& estimate);

    // After a safety stop, with the robot standing: starts reversing when the echo ahead is
    // nearer than clear_ahead_m and there is ground behind to reverse onto. `reversing` false
    // when it does not start (message: why, "" when nothing needs it).
    BackOffStep begin(const Echo& ahead, const Estimate& estimate, const Waypoint& destination, int64_t utime);
    // While active(): REVERSE until it is back_off_m (or the ground it drove on) from where it
    // began, the echo ahead is clear_ahead_m away or gone, `rear_stop` (a sensor behind), or
    // longest_us has passed since it began.
    BackOffStep step(const Estimate& estimate, const std::optional<Echo>& ahead,
                     const std::optional<std::string>& rear_stop, int64_t utime);

    bool active() const { return active_; }
    // Backing off again would be the tries+1-th time towards this destination.
    bool exhausted(const Waypoint& destination) const;
    int backed_off() const { return total_; }  // since the pathfinder started

private:
    BackOffSettings settings_;
    std::optional<Estimate> last_;  // the estimate of the group before (track)
    double straight_m_ = 0.0;       // driven straight forward since the last turn
    bool active_ = false;
    double began_x_ = 0.0, began_y_ = 0.0;
    int64_t began_utime_ = 0;
    double limit_m_ = 0.0;           // this back-off goes at most this far
    std::optional<Waypoint> destination_;  // the one the tries count towards
    int tries_ = 0;
    int total_ = 0;
};

}  // namespace diddy::pathfinder
