#pragma once
// What diddy-ctl calibrate rotation and speed hear on DIDDY_MEASUREMENT: the robot's clock
// (the newest utime of any measurement: the simulator's time in simulation), which sensors
// publish a given load (to choose the one of a component instance), and the values of one
// sensor's load while a drive lasts (the magnetometer's bearings, the accelerometer's x).

#include "bus.hpp"
#include "recorded_values.hpp"

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace diddy::ctl {

struct TimedValue {
    int64_t utime = 0;
    double value = 0.0;
};

class MeasurementRecorder {
public:
    explicit MeasurementRecorder(runtime::Bus& bus);
    ~MeasurementRecorder();
    MeasurementRecorder(const MeasurementRecorder&) = delete;
    MeasurementRecorder& operator=(const MeasurementRecorder&) = delete;

    // The sensor of a component instance that publishes `load`: the one named `preferred` (a
    // sensor component's measurements carry its instance name unless its config says
    // otherwise), else the only other sensor that publishes the load. Waits for it at most
    // `timeout`. nullopt when none or several others were heard: `heard` says which (with the
    // number of measurements of each).
    std::optional<std::string> choose_sensor(const std::string& load, const std::string& preferred,
                                             std::chrono::milliseconds timeout,
                                             std::map<std::string, uint64_t>& heard);
    // Waits until any measurement has come, at most `timeout`; false when none did.
    bool wait_for_any(std::chrono::milliseconds timeout);

    // From now on keeps `sensor`'s values of `load`, forgetting those kept before.
    void record(const std::string& sensor, const std::string& load);
    std::vector<TimedValue> values() const;
    // The newest utime of any measurement (0 before the first): the robot's clock, and the
    // stamp of the engine power diddy-ctl publishes.
    int64_t newest_utime() const;
    // When the last value of the recorded sensor and load came (steady clock).
    std::chrono::steady_clock::time_point last_arrival() const;

private:
    runtime::Bus& bus_;
    runtime::Bus::SubscriptionId subscription_;
    mutable std::mutex mutex_;
    std::condition_variable arrived_;
    std::map<std::string, std::map<std::string, uint64_t>> heard_;  // by load, then sensor: how many
    int64_t newest_utime_ = 0;
    std::string recorded_sensor_;
    std::string recorded_load_;
    RecordedValues<TimedValue> recorded_;
};

}  // namespace diddy::ctl
