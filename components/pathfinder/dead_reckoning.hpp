#pragma once
// Dead reckoning, `estimator = "dead_reckoning"` (the thesis's PhysicalStateHandler, equations 7.2-7.5): integrates the
// measured forward acceleration along the measured bearing.
//
// Fixed from the thesis: the acceleration keeps its sign (the body x load itself, not
// sqrt(x^2 + y^2)), the step is the trapezoid of the old and new velocity, time comes from
// the samples' utime (never the wall clock), and the velocity never crosses 0 by integration:
// it stays >= 0 but while the robot is driven backwards (the safety layer's REVERSE) or still
// slowing from it (v < 0), where it stays <= 0.

#include "estimate.hpp"
#include "sample.hpp"

#include <cstdint>
#include <optional>

namespace diddy::pathfinder {

class DeadReckoning {
public:
    explicit DeadReckoning(const StartPose& start);

    // Applies one group: its bearing first, then its acceleration, then moves over the time
    // since the previous group (none for the first). A value the group lacks keeps its last value.
    // `reversing`: the engines drive the robot backwards over that interval.
    void apply(const Sample& group, bool reversing = false);

    const Estimate& estimate() const { return estimate_; }
    // The utime of the last group applied; none before the first.
    std::optional<int64_t> last_utime() const { return last_utime_; }

    // The robot is known to stand (Standstill): the velocity is 0, whatever was integrated.
    void stand_still() { estimate_.velocity_mps = 0.0; }

    // Continues from a saved estimate (a reload).
    void restore(const Estimate& estimate, std::optional<int64_t> last_utime);

private:
    Estimate estimate_;
    std::optional<int64_t> last_utime_;
};

}  // namespace diddy::pathfinder
