#include "measurement_recorder.hpp"

#include <diddy/channels.hpp>
#include <diddy/measurement_t.hpp>

#include <algorithm>

namespace diddy::ctl {

MeasurementRecorder::MeasurementRecorder(runtime::Bus& bus) : bus_(bus) {
    subscription_ = bus_.subscribe<measurement_t>(channel::measurement, [this](const measurement_t& measurement) {
        std::lock_guard lock(mutex_);
        newest_utime_ = std::max(newest_utime_, measurement.utime);
        for (const auto& load : measurement.loads) {
            ++heard_[load.description][measurement.sensor];
            if (measurement.sensor == recorded_sensor_ && load.description == recorded_load_) {
                recorded_.add({measurement.utime, load.value});
            }
        }
        arrived_.notify_all();
    });
}

MeasurementRecorder::~MeasurementRecorder() { bus_.unsubscribe(subscription_); }

std::optional<std::string> MeasurementRecorder::choose_sensor(const std::string& load, const std::string& preferred,
                                                              std::chrono::milliseconds timeout,
                                                              std::map<std::string, uint64_t>& heard) {
    std::unique_lock lock(mutex_);
    arrived_.wait_for(lock, timeout, [&] {
        const auto sensors = heard_.find(load);
        return sensors != heard_.end() && sensors->second.count(preferred) > 0;
    });
    const auto sensors = heard_.find(load);
    heard = sensors == heard_.end() ? std::map<std::string, uint64_t>{} : sensors->second;
    if (heard.count(preferred) > 0) return preferred;
    if (heard.size() == 1) return heard.begin()->first;
    return std::nullopt;
}

bool MeasurementRecorder::wait_for_any(std::chrono::milliseconds timeout) {
    std::unique_lock lock(mutex_);
    return arrived_.wait_for(lock, timeout, [&] { return newest_utime_ != 0; });
}

void MeasurementRecorder::record(const std::string& sensor, const std::string& load) {
    std::lock_guard lock(mutex_);
    recorded_sensor_ = sensor;
    recorded_load_ = load;
    recorded_.restart();
}

std::vector<TimedValue> MeasurementRecorder::values() const {
    std::lock_guard lock(mutex_);
    return recorded_.values();
}

int64_t MeasurementRecorder::newest_utime() const {
    std::lock_guard lock(mutex_);
    return newest_utime_;
}

std::chrono::steady_clock::time_point MeasurementRecorder::last_arrival() const {
    std::lock_guard lock(mutex_);
    return recorded_.last_arrival();
}

}  // namespace diddy::ctl
