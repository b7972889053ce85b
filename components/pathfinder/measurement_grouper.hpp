#pragma once
// Puts the measurements of one instant together, so that the estimate does not depend on
// the order in which the magnetometer's and the accelerometer's messages arrive: a lockstep
// simulation then gives the same trajectory, bit for bit, every run.
//
// Grouping on: the samples of one utime form a group. The oldest group is ready when it
// holds a bearing and an x acceleration; or when a newer group already holds the input it
// lacks (then that input's sample of its instant was lost, not late: the sensor has moved
// on); or when more than kMaxWaiting groups wait (a sensor that stopped must not hold the
// others back for good). Groups are ready in utime order. The two sensors' components run
// on threads of their own, so one may be a step or two behind the other on a busy machine:
// its late sample still joins its group. Grouping off: every sample is a group of its own,
// ready at once. Either way, a sample older than the last ready group is refused here as late:
// the pathfinder's EstimateHistory takes it into its group and filters again from there.

#include "sample.hpp"

#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <vector>

namespace diddy::pathfinder {

struct GroupingOutcome {
    std::vector<Sample> ready;  // to process now, oldest first
    std::string rejection;      // set when the sample was refused (then nothing is ready)
    bool late = false;          // refused because its group was processed already (the pathfinder may still use it)
};

class MeasurementGrouper {
public:
    // At 100 Hz, 80 ms of one sensor's samples waiting for the other's.
    static constexpr std::size_t kMaxWaiting = 8;

    explicit MeasurementGrouper(bool group_by_utime) : group_by_utime_(group_by_utime) {}

    GroupingOutcome add(const Sample& sample);

    std::optional<int64_t> last_ready_utime() const { return last_ready_utime_; }
    // The groups still waiting for an input, oldest first (grouping on only).
    const std::deque<Sample>& waiting() const { return waiting_; }

    // Continues from saved state (a reload).
    void restore(std::optional<int64_t> last_ready_utime, std::deque<Sample> waiting);

private:
    // Adds the sample to its group, or says why it cannot join it.
    std::string join(const Sample& sample);
    bool front_is_ready() const;

    bool group_by_utime_;
    std::optional<int64_t> last_ready_utime_;
    std::deque<Sample> waiting_;  // by utime, all newer than last_ready_utime_
};

}  // namespace diddy::pathfinder
