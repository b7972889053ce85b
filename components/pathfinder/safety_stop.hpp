#pragma once
// The safety layer below the planner: the robot never drives on into what its range sensors
// see right ahead, whatever the route says (the costmap may not have it yet, the estimate may
// be off). The navigator's FORWARD becomes a stop while a fresh echo from a sensor looking
// ahead is nearer than stop_within_m; the costmap has marked it by then, and the replanned
// route turns the robot away from it. A robot that stopped too near to turn backs off first
// (back_off.hpp); while it reverses, a sensor looking behind stops it the same way.

#include "range_observation.hpp"

#include <cstdint>
#include <map>
#include <optional>
#include <string>

namespace diddy::pathfinder {

struct SafetySettings {
    double stop_within_m = 0.15;   // an echo nearer than this (from the sensor) stops the robot; 0: never
    double ahead_within_deg = 20.0;  // a sensor looks ahead (or behind) when its mount's yaw is within this of forward (or back)
    int64_t fresh_for_us = 500'000;  // an echo older than this (or stamped this far ahead) no longer counts
};

// The nearest fresh echo on one side: which sensor, and how far from it.
struct Echo {
    std::string sensor;
    double range_m = 0.0;
    double mount_x_m = 0.0;  // where the sensor sits, forward of the robot's centre
};

class SafetyStop {
public:
    explicit SafetyStop(const SafetySettings& settings) : settings_(settings) {}

    // The newest measurement of each sensor, by name.
    void observe(const std::string& sensor, int64_t utime, const RangeMeasurement& measurement);

    // Why the robot must not drive forward at `utime` towards a destination `to_go_m` ahead of
    // its centre: "range_front reads 0.12 m ahead (safety_stop_m 0.15)", or nullopt. An echo
    // further from the centre than the destination and safety_stop_m is not in the way: the
    // robot stops at its destination before it (a corner of the route beside a wall).
    std::optional<std::string> why_stop(int64_t utime, double to_go_m) const;
    // Why the robot must not drive backwards: a sensor looking behind reads nearer than
    // stop_within_m. nullopt when none does, also when the robot has no sensor there.
    std::optional<std::string> why_stop_reversing(int64_t utime) const;
    // Why the robot must not turn in place: an echo ahead nearer the centre than its corners
    // reach turning (`turning_radius_m`, half the footprint's diagonal).
    std::optional<std::string> why_stop_turning(int64_t utime, double turning_radius_m) const;

    // The nearest fresh echo from a sensor looking ahead, at any range.
    std::optional<Echo> nearest_ahead(int64_t utime) const;

private:
    struct Sighting {
        int64_t utime = 0;
        RangeMeasurement measurement;
    };
    enum class Facing { ahead, behind };
    // The nearest fresh echo from a sensor facing that way, nearer than `within_m` and, ahead,
    // within `reach_m` of the centre.
    std::optional<Echo> nearest(int64_t utime, Facing facing, double within_m, double reach_m) const;

    SafetySettings settings_;
    std::map<std::string, Sighting> newest_;
};

}  // namespace diddy::pathfinder
