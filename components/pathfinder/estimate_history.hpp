#pragma once
// The groups processed in the last max_lateness_ms, each with the estimator as it was before
// it: what lets a late sample be used instead of dropped. A sample that arrives after a newer
// group was processed (a host stalled, the loop split over two hosts on a LAN) goes into its
// group here, or makes a group of its own in utime order, and the pathfinder filters again
// from that group on. The result is the one the samples would have given in time; the
// decisions already published stay as they were. Older than the window, the sample is
// refused and counted.

#include "estimator.hpp"
#include "map_localisation.hpp"
#include "movement_state.hpp"
#include "sample.hpp"
#include "standstill.hpp"

#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <vector>

namespace diddy::pathfinder {

struct HistoryEntry {
    Sample group;
    MovementState decided_before = MovementState::stopped;  // what the navigator had decided before it
    Estimator before;                                        // the estimator before the group
    Standstill standstill_before;
    // Range readings applied after the group (localisation against the map): those from after
    // the group before it up to its own utime, in applied_before order.
    std::vector<TimedRange> ranges;
};

struct Placement {
    std::optional<std::size_t> replay_from;  // set when the sample was taken: filter again from this entry
    std::string rejection;                   // why not, otherwise
    bool too_late = false;                   // older than the window
};

class EstimateHistory {
public:
    explicit EstimateHistory(int64_t max_lateness_us) : max_lateness_us_(max_lateness_us) {}

    // After each group processed in time; forgets what the window has left behind.
    void record(HistoryEntry entry);
    // Puts a late sample into its group (or a new one); says where to filter again from.
    Placement place(const Sample& late);
    // A range reading for a group already processed: into the first group at or after its
    // utime, in order among that group's; says where to filter again from. None when it is
    // older than every group kept.
    std::optional<std::size_t> place(const TimedRange& late);
    // The first entry whose interval (from the entry before it) was driven with a power from
    // `utime` on: where to filter again from when that power turns out other than expected.
    std::optional<std::size_t> first_driven_from(int64_t utime) const;

    std::deque<HistoryEntry>& entries() { return entries_; }
    int64_t max_lateness_us() const { return max_lateness_us_; }
    void clear() { entries_.clear(); }

private:
    int64_t max_lateness_us_;
    std::deque<HistoryEntry> entries_;  // by group utime
};

}  // namespace diddy::pathfinder
