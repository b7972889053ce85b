#pragma once
// Puts the measurements of one instant together, so that the estimate does not depend on
// the order in which the magnetometer's and the accelerometer's messages arrive: a lockstep
// simulation then gives the same trajectory, bit for bit, every run.
//
// Grouping on: a group (all samples with one utime) is ready as soon as it holds a bearing
// and an x acceleration, or when a sample with a newer utime arrives (the older group is
// then ready as it is). Grouping off: every sample is a group of its own, ready at once.
// Either way, a sample older than the last ready group is refused.

#include "sample.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace diddy::pathfinder {

struct GroupingOutcome {
    std::vector<Sample> ready;     // to process now, oldest first
    std::string rejection;           // set when the sample was refused (then nothing is ready)
};

class MeasurementGrouper {
public:
    explicit MeasurementGrouper(bool group_by_utime) : group_by_utime_(group_by_utime) {}

    GroupingOutcome add(const Sample& sample);

    std::optional<int64_t> last_ready_utime() const { return last_ready_utime_; }
    // The group still waiting for its other half (grouping on only).
    const std::optional<Sample>& pending() const { return pending_; }

    // Continues from saved state (a reload).
    void restore(std::optional<int64_t> last_ready_utime, std::optional<Sample> pending);

private:
    void make_ready(const Sample& group, GroupingOutcome& outcome);

    bool group_by_utime_;
    std::optional<int64_t> last_ready_utime_;
    std::optional<Sample> pending_;
};

}  // namespace diddy::pathfinder
