#include "loss_tracker.hpp"

#include <algorithm>

namespace diddy::dbwriter {

void LossTracker::resume(const std::string& sensor, const SensorLoss& stored) {
    sensors_[sensor] = {stored, {{stored.session, stored.last_seq}}};
}

SeqObservation LossTracker::observe(const std::string& sensor, int64_t session, int64_t seq) {
    SeqObservation observation;
    if (sensors_.size() >= kMaxSensors && sensors_.count(sensor) == 0) make_room();
    Tracked& tracked = sensors_[sensor];
    tracked.heard = ++observations_;
    auto known = std::find_if(tracked.sessions.begin(), tracked.sessions.end(),
                              [&](const auto& entry) { return entry.first == session; });
    if (known == tracked.sessions.end()) {
        observation.new_session = true;
        tracked.sessions.emplace_back(session, seq);
        if (tracked.sessions.size() > kSessionsPerSensor) tracked.sessions.erase(tracked.sessions.begin());
    } else {
        observation.previous_seq = known->second;
        // In a wider type: hostile seqs near INT64_MIN or INT64_MAX must not overflow.
        const __int128 gap = static_cast<__int128>(seq) - known->second - 1;
        if (gap > 0 && gap <= kMaxGap) {
            observation.lost = static_cast<int64_t>(gap);
        } else if (gap != 0) {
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

void LossTracker::make_room() {
    // Rare (only past kMaxSensors names), so a scan is fine: the longest unheard tenth goes.
    std::vector<uint64_t> heard;
    for (const auto& [name, tracked] : sensors_) heard.push_back(tracked.heard);
    auto tenth = heard.begin() + static_cast<std::ptrdiff_t>(heard.size() / 10);
    std::nth_element(heard.begin(), tenth, heard.end());
    const uint64_t oldest_kept = *tenth;
    for (auto entry = sensors_.begin(); entry != sensors_.end();) {
        entry = entry->second.heard < oldest_kept ? sensors_.erase(entry) : std::next(entry);
    }
}

const SensorLoss* LossTracker::find(const std::string& sensor) const {
    auto entry = sensors_.find(sensor);
    return entry == sensors_.end() ? nullptr : &entry->second.totals;
}

}  // namespace diddy::dbwriter
