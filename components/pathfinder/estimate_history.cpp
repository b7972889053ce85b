#include "estimate_history.hpp"

#include "text.hpp"

#include <algorithm>

namespace diddy::pathfinder {

void EstimateHistory::record(HistoryEntry entry) {
    entries_.push_back(std::move(entry));
    const int64_t horizon = entries_.back().group.utime - max_lateness_us_;
    while (!entries_.empty() && entries_.front().group.utime < horizon) entries_.pop_front();
}

std::optional<std::size_t> EstimateHistory::place(const TimedRange& late) {
    // Before the front entry's group it may belong to one no longer kept (as a late sample).
    if (entries_.empty() || late.utime < entries_.front().group.utime) return std::nullopt;
    auto at = std::lower_bound(entries_.begin(), entries_.end(), late.utime,
                               [](const HistoryEntry& entry, int64_t utime) { return entry.group.utime < utime; });
    if (at == entries_.end()) return std::nullopt;  // after every group: not late
    insert_in_order(at->ranges, late);
    return static_cast<std::size_t>(at - entries_.begin());
}

Placement EstimateHistory::place(const Sample& late) {
    Placement placement;
    const int64_t newest = entries_.empty() ? late.utime : entries_.back().group.utime;
    if (max_lateness_us_ <= 0 || entries_.empty() || late.utime < newest - max_lateness_us_ ||
        late.utime < entries_.front().group.utime) {
        placement.too_late = true;
        placement.rejection = "utime " + std::to_string(late.utime) + " came " +
                              number_text(static_cast<double>(newest - late.utime) / 1e3) +
                              " ms after a newer group was processed: later than max_lateness_ms = " +
                              std::to_string(max_lateness_us_ / 1000) + ", too late to use";
        return placement;
    }
    auto at = std::lower_bound(entries_.begin(), entries_.end(), late.utime,
                               [](const HistoryEntry& entry, int64_t utime) { return entry.group.utime < utime; });
    if (at != entries_.end() && at->group.utime == late.utime) {
        Sample& group = at->group;
        if ((late.bearing_deg && group.bearing_deg) || (late.acceleration_x_mps2 && group.acceleration_x_mps2)) {
            placement.rejection = "the group at utime " + std::to_string(late.utime) + " already has " +
                                  (late.bearing_deg && group.bearing_deg ? "a bearing" : "an x acceleration");
            return placement;
        }
        if (late.bearing_deg) group.bearing_deg = late.bearing_deg;
        if (late.acceleration_x_mps2) group.acceleration_x_mps2 = late.acceleration_x_mps2;
    } else {
        // A group of its own between two processed ones: the estimator before it is the one
        // before the next (the state after the one before it).
        HistoryEntry entry{late, at->decided_before, at->before, at->standstill_before, {}};
        // The range readings up to its utime now follow it, as they would have in time.
        auto& later = at->ranges;
        const auto split = std::find_if(later.begin(), later.end(), [&](const TimedRange& r) { return r.utime > late.utime; });
        entry.ranges.assign(std::make_move_iterator(later.begin()), std::make_move_iterator(split));
        later.erase(later.begin(), split);
        at = entries_.insert(at, std::move(entry));
    }
    placement.replay_from = static_cast<std::size_t>(at - entries_.begin());
    return placement;
}

std::optional<std::size_t> EstimateHistory::first_driven_from(int64_t utime) const {
    for (std::size_t i = 1; i < entries_.size(); ++i) {
        if (entries_[i - 1].group.utime >= utime) return i;
    }
    return std::nullopt;
}

}  // namespace diddy::pathfinder
