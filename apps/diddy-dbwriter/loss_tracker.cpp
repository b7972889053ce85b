#include "loss_tracker.hpp"

namespace diddy::dbwriter {

void LossTracker::resume(const std::string& sensor, const SensorLoss& stored) { sensors_[sensor] = stored; }

SeqObservation LossTracker::observe(const std::string& sensor, int64_t seq) {
    SeqObservation observation;
    auto [entry, first] = sensors_.try_emplace(sensor);
    SensorLoss& state = entry->second;
    if (!first) {
        observation.previous_seq = state.last_seq;
        if (seq > state.last_seq + 1) {
            observation.lost = seq - state.last_seq - 1;
        } else if (seq <= state.last_seq) {
            observation.restarted = true;
        }
    }
    state.last_seq = seq;
    state.received += 1;
    state.lost += observation.lost;
    lost_total_ += observation.lost;
    return observation;
}

const SensorLoss* LossTracker::find(const std::string& sensor) const {
    auto entry = sensors_.find(sensor);
    return entry == sensors_.end() ? nullptr : &entry->second;
}

}  // namespace diddy::dbwriter
