#include "field_recorder.hpp"

#include <diddy/channels.hpp>
#include <diddy/raw_magnetometer_t.hpp>

namespace diddy::ctl {

FieldRecorder::FieldRecorder(runtime::Bus& bus) : bus_(bus) {
    subscription_ = bus_.subscribe<raw_magnetometer_t>(channel::raw_magnetometer, [this](const raw_magnetometer_t& raw) {
        std::lock_guard lock(mutex_);
        ++heard_[raw.sensor];
        newest_utime_[raw.sensor] = raw.utime;
        if (recording_ && raw.sensor == recorded_sensor_) {
            recorded_.add({raw.utime, {raw.field_ut[0], raw.field_ut[1], raw.field_ut[2]}});
        }
        arrived_.notify_all();
    });
}

FieldRecorder::~FieldRecorder() { bus_.unsubscribe(subscription_); }

std::map<std::string, uint64_t> FieldRecorder::wait_for_sensor(const std::string& sensor,
                                                                std::chrono::milliseconds timeout) {
    std::unique_lock lock(mutex_);
    arrived_.wait_for(lock, timeout, [&] { return sensor.empty() ? !heard_.empty() : heard_.count(sensor) > 0; });
    return heard_;
}

void FieldRecorder::record(const std::string& sensor) {
    std::lock_guard lock(mutex_);
    recorded_sensor_ = sensor;
    recording_ = true;
    recorded_.restart();
}

std::vector<FieldSample> FieldRecorder::samples() const {
    std::lock_guard lock(mutex_);
    return recorded_.values();
}

std::size_t FieldRecorder::count() const {
    std::lock_guard lock(mutex_);
    return recorded_.values().size();
}

int64_t FieldRecorder::newest_utime() const {
    std::lock_guard lock(mutex_);
    const auto newest = newest_utime_.find(recorded_sensor_);
    return newest == newest_utime_.end() ? 0 : newest->second;
}

std::chrono::steady_clock::time_point FieldRecorder::last_arrival() const {
    std::lock_guard lock(mutex_);
    return recorded_.last_arrival();
}

}  // namespace diddy::ctl
