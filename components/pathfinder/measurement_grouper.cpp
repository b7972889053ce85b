#include "measurement_grouper.hpp"

namespace diddy::pathfinder {

void MeasurementGrouper::make_ready(const Sample& group, GroupingOutcome& outcome) {
    outcome.ready.push_back(group);
    last_ready_utime_ = group.utime;
}

GroupingOutcome MeasurementGrouper::add(const Sample& sample) {
    GroupingOutcome outcome;
    const std::string utime = std::to_string(sample.utime);
    if (!group_by_utime_) {
        if (last_ready_utime_ && sample.utime < *last_ready_utime_) {
            outcome.rejection = "utime " + utime + " is older than the last processed measurement (utime " +
                                std::to_string(*last_ready_utime_) + ")";
            return outcome;
        }
        make_ready(sample, outcome);
        return outcome;
    }

    // Equal counts as old here: that group has been processed, and adding to it now
    // would make the result depend on arrival order.
    if (last_ready_utime_ && sample.utime <= *last_ready_utime_) {
        outcome.rejection = sample.utime == *last_ready_utime_
                                ? "the group at utime " + utime + " was already processed"
                                : "utime " + utime + " is older than the last processed group (utime " +
                                      std::to_string(*last_ready_utime_) + ")";
        return outcome;
    }
    if (!pending_) {
        pending_ = sample;
    } else if (sample.utime < pending_->utime) {
        // A newer utime is already waiting, so this group is over: process it as it is.
        make_ready(sample, outcome);
        return outcome;
    } else if (sample.utime > pending_->utime) {
        make_ready(*pending_, outcome);
        pending_ = sample;
    } else {
        if (sample.bearing_deg && pending_->bearing_deg) {
            outcome.rejection = "the group at utime " + utime + " already has a bearing";
            return outcome;
        }
        if (sample.acceleration_x_mps2 && pending_->acceleration_x_mps2) {
            outcome.rejection = "the group at utime " + utime + " already has an x acceleration";
            return outcome;
        }
        if (sample.bearing_deg) pending_->bearing_deg = sample.bearing_deg;
        if (sample.acceleration_x_mps2) pending_->acceleration_x_mps2 = sample.acceleration_x_mps2;
    }
    if (pending_->complete()) {
        make_ready(*pending_, outcome);
        pending_.reset();
    }
    return outcome;
}

void MeasurementGrouper::restore(std::optional<int64_t> last_ready_utime, std::optional<Sample> pending) {
    last_ready_utime_ = last_ready_utime;
    pending_ = std::move(pending);
}

}  // namespace diddy::pathfinder
