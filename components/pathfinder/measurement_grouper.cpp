#include "measurement_grouper.hpp"

#include <algorithm>

namespace diddy::pathfinder {

GroupingOutcome MeasurementGrouper::add(const Sample& sample) {
    GroupingOutcome outcome;
    // Texts are made only for a rejection: this runs for every measurement.
    const auto utime = [&] { return std::to_string(sample.utime); };
    if (!group_by_utime_) {
        if (last_ready_utime_ && sample.utime < *last_ready_utime_) {
            outcome.rejection = "utime " + utime() + " is older than the last processed measurement (utime " +
                                std::to_string(*last_ready_utime_) + ")";
            outcome.late = true;
            return outcome;
        }
        outcome.ready.push_back(sample);
        last_ready_utime_ = sample.utime;
        return outcome;
    }

    // Equal counts as old here: that group has been processed, and adding to it now
    // would make the result depend on arrival order.
    if (last_ready_utime_ && sample.utime <= *last_ready_utime_) {
        outcome.rejection = sample.utime == *last_ready_utime_
                                ? "the group at utime " + utime() + " was already processed"
                                : "utime " + utime() + " is older than the last processed group (utime " +
                                      std::to_string(*last_ready_utime_) + ")";
        outcome.late = true;
        return outcome;
    }
    outcome.rejection = join(sample);
    if (!outcome.rejection.empty()) {
        return outcome;
    }
    while (!waiting_.empty() && front_is_ready()) {
        outcome.ready.push_back(waiting_.front());
        last_ready_utime_ = waiting_.front().utime;
        waiting_.pop_front();
    }
    return outcome;
}

std::string MeasurementGrouper::join(const Sample& sample) {
    auto at = std::lower_bound(waiting_.begin(), waiting_.end(), sample.utime,
                               [](const Sample& group, int64_t utime) { return group.utime < utime; });
    if (at == waiting_.end() || at->utime != sample.utime) {
        waiting_.insert(at, sample);
        return "";
    }
    if (sample.bearing_deg && at->bearing_deg) {
        return "the group at utime " + std::to_string(sample.utime) + " already has a bearing";
    }
    if (sample.acceleration_x_mps2 && at->acceleration_x_mps2) {
        return "the group at utime " + std::to_string(sample.utime) + " already has an x acceleration";
    }
    if (sample.bearing_deg) at->bearing_deg = sample.bearing_deg;
    if (sample.acceleration_x_mps2) at->acceleration_x_mps2 = sample.acceleration_x_mps2;
    return "";
}

bool MeasurementGrouper::front_is_ready() const {
    const Sample& oldest = waiting_.front();
    if (oldest.complete() || waiting_.size() > kMaxWaiting) {
        return true;
    }
    // A newer group holds the input this one lacks: that input's sample of this instant was lost.
    return std::any_of(waiting_.begin() + 1, waiting_.end(), [&](const Sample& newer) {
        return (!oldest.bearing_deg && newer.bearing_deg) || (!oldest.acceleration_x_mps2 && newer.acceleration_x_mps2);
    });
}

void MeasurementGrouper::restore(std::optional<int64_t> last_ready_utime, std::deque<Sample> waiting) {
    last_ready_utime_ = last_ready_utime;
    waiting_ = std::move(waiting);
}

}  // namespace diddy::pathfinder
