#include "field_recorder.hpp"

#include <diddy/channels.hpp>
#include <diddy/raw_magnetometer_t.hpp>

namespace diddy::ctl {

namespace {
// A sensor at 100 Hz for an hour: beyond that the oldest half goes (a calibration takes minutes).
constexpr std::size_t kMaxSamples = 360'000;
}  // namespace

FieldRecorder::FieldRecorder(runtime::Bus& bus) : bus_(bus) {
    subscription_ = bus_.subscribe<raw_magnetometer_t>(channel::raw_magnetometer, [this](const raw_magnetometer_t& raw) {
        std::lock_guard lock(mutex_);
        ++heard_[raw.sensor];
        newest_utime_[raw.sensor] = raw.utime;
        if (recording_ && raw.sensor == recorded_sensor_) {
            if (samples_.size() >= kMaxSamples) samples_.erase(samples_.begin(), samples_.begin() + kMaxSamples / 2);
            samples_.push_back({raw.utime, {raw.field_ut[0], raw.field_ut[1], raw.field_ut[2]}});
            last_arrival_ = std::chrono::steady_clock::now();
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
    samples_.clear();
    last_arrival_ = std::chrono::steady_clock::now();  // silence is counted from here
}

std::vector<FieldSample> FieldRecorder::samples() const {
    std::lock_guard lock(mutex_);
    return samples_;
}

std::size_t FieldRecorder::count() const {
    std::lock_guard lock(mutex_);
    return samples_.size();
}

int64_t FieldRecorder::newest_utime() const {
    std::lock_guard lock(mutex_);
    const auto newest = newest_utime_.find(recorded_sensor_);
    return newest == newest_utime_.end() ? 0 : newest->second;
}

std::chrono::steady_clock::time_point FieldRecorder::last_arrival() const {
    std::lock_guard lock(mutex_);
    return last_arrival_;
}

}  // namespace diddy::ctl
