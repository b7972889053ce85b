#include "loss_tracker.hpp"

#include <algorithm>

namespace diddy::dbwriter {

void LossTracker::resume(const std::string& sensor, const SensorLoss& stored) {
    sensors_[sensor] = {stored, {{stored.session, stored.last_seq}}};
}

SeqObservation LossTracker::observe(const std::string& sensor, int64_t session, int64_t seq) {
    SeqObservation observation;
    Tracked& tracked = sensors_[sensor];
    auto known = std::find_if(tracked.sessions.begin(), tracked.sessions.end(),
                              [&](const auto& entry) { return entry.first == session; });
    if (known == tracked.sessions.end()) {
        observation.new_session = true;
        tracked.sessions.emplace_back(session, seq);
        if (tracked.sessions.size() > kSessionsPerSensor) tracked.sessions.erase(tracked.sessions.begin());
    } else {
        observation.previous_seq = known->second;
        if (seq > known->second + 1) {
            observation.lost = seq - known->second - 1;
        } else if (seq <= known->second) {
            observation.restarted = true;
        }
        known->second = seq;
        std::rotate(known, known + 1, tracked.sessions.end());  // the newest last
    }
    tracked.totals.last_seq = seq;
    tracked.totals.session = session;
    tracked.totals.received += 1;
    tracked.totals.lost += observation.lost;
    lost_total_ += observation.lost;
    return observation;
}

const SensorLoss* LossTracker::find(const std::string& sensor) const {
    auto entry = sensors_.find(sensor);
    return entry == sensors_.end() ? nullptr : &entry->second.totals;
}

}  // namespace diddy::dbwriter
