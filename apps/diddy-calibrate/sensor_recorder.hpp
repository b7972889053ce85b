#pragma once
// What a calibration hears from the sensors on one channel while a turn or a drive lasts:
// which sensors publish which load (to choose the one of a component instance, or to name
// those heard when the one asked for is not among them), the robot's clock (the newest utime
// heard: the simulator's time in simulation, which the engine power it publishes is stamped
// with, as the robot stamps its own), and the values of one sensor's load in the order they
// came, with when the last came, from which it tells a sensor gone silent.
//
// The one recorder of both channels: channel_recorders.hpp's FieldRecorder and
// MeasurementRecorder only subscribe it to DIDDY_RAW_MAG and DIDDY_MEASUREMENT and offer()
// what they hear.

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace diddy::ctl {

template <typename Value>
class SensorRecorder {
public:
    SensorRecorder() = default;
    SensorRecorder(const SensorRecorder&) = delete;
    SensorRecorder& operator=(const SensorRecorder&) = delete;

    // One value of `sensor`'s `load`, stamped `utime` by the sensor. Called by the bus
    // handler, on the bus's thread.
    void offer(const std::string& sensor, const std::string& load, int64_t utime, const Value& value) {
        std::lock_guard lock(mutex_);
        ++heard_[load][sensor];
        newest_utime_ = std::max(newest_utime_, utime);
        if (recording_ && sensor == recorded_sensor_ && load == recorded_load_) {
            if (values_.size() >= kMaxValues) values_.erase(values_.begin(), values_.begin() + kMaxValues / 2);
            values_.push_back(value);
            last_arrival_ = std::chrono::steady_clock::now();
        }
        arrived_.notify_all();
    }

    // Waits until `sensor` ("" = any sensor) has published `load`, at most `timeout`; returns
    // how many values of it each sensor has published so far.
    std::map<std::string, uint64_t> wait_for_sensor(const std::string& load, const std::string& sensor,
                                                    std::chrono::milliseconds timeout) {
        std::unique_lock lock(mutex_);
        arrived_.wait_for(lock, timeout, [&] {
            const auto& sensors = heard_[load];
            return sensor.empty() ? !sensors.empty() : sensors.count(sensor) > 0;
        });
        return heard_[load];
    }

    // The sensor of a component instance that publishes `load`: the one named `preferred` (a
    // sensor component's measurements carry its instance name unless its config says
    // otherwise), else the only other sensor that publishes the load ("" prefers none: the
    // only sensor). Waits for `preferred` at most `timeout`. nullopt when none or several
    // others were heard: `heard` says which (with the number of values of each).
    std::optional<std::string> choose_sensor(const std::string& load, const std::string& preferred,
                                             std::chrono::milliseconds timeout,
                                             std::map<std::string, uint64_t>& heard) {
        heard = wait_for_sensor(load, preferred, timeout);
        if (!preferred.empty() && heard.count(preferred) > 0) return preferred;
        if (heard.size() == 1) return heard.begin()->first;
        return std::nullopt;
    }

    // Waits until anything has come, at most `timeout`; false when nothing did.
    bool wait_for_any(std::chrono::milliseconds timeout) {
        std::unique_lock lock(mutex_);
        return arrived_.wait_for(lock, timeout, [&] { return newest_utime_ != 0; });
    }

    // From now on keeps `sensor`'s values of `load`, forgetting those kept before; silence is
    // counted from now.
    void record(const std::string& sensor, const std::string& load) {
        std::lock_guard lock(mutex_);
        recording_ = true;
        recorded_sensor_ = sensor;
        recorded_load_ = load;
        values_.clear();
        last_arrival_ = std::chrono::steady_clock::now();
    }
    // Keeps nothing more (what comes while the robot brakes is no part of the turn); values()
    // still has what was kept.
    void stop() {
        std::lock_guard lock(mutex_);
        recording_ = false;
    }

    std::vector<Value> values() const {
        std::lock_guard lock(mutex_);
        return values_;
    }
    // The newest utime heard from any sensor on the channel (0 before the first): the robot's
    // clock.
    int64_t newest_utime() const {
        std::lock_guard lock(mutex_);
        return newest_utime_;
    }
    // When the last value recorded came, or record() was called after it (steady clock).
    std::chrono::steady_clock::time_point last_arrival() const {
        std::lock_guard lock(mutex_);
        return last_arrival_;
    }

private:
    // A sensor at 100 Hz for an hour: beyond that the oldest half goes (a calibration's turn or
    // drive takes minutes at most), so that a recorder left running cannot grow without bound.
    static constexpr std::size_t kMaxValues = 360'000;

    mutable std::mutex mutex_;
    std::condition_variable arrived_;
    std::map<std::string, std::map<std::string, uint64_t>> heard_;  // by load, then sensor: how many
    int64_t newest_utime_ = 0;
    bool recording_ = false;
    std::string recorded_sensor_;
    std::string recorded_load_;
    std::vector<Value> values_;
    std::chrono::steady_clock::time_point last_arrival_;
};

}  // namespace diddy::ctl
