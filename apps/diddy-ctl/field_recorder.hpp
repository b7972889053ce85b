#pragma once
// What diddy-ctl calibrate hears on DIDDY_RAW_MAG: which sensors publish there (to name them
// when the one asked for is not among them), and the samples of the one it calibrates.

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

struct FieldSample {
    int64_t utime = 0;
    double field_ut[3] = {0.0, 0.0, 0.0};  // body frame
};

class FieldRecorder {
public:
    explicit FieldRecorder(runtime::Bus& bus);
    ~FieldRecorder();
    FieldRecorder(const FieldRecorder&) = delete;
    FieldRecorder& operator=(const FieldRecorder&) = delete;

    // Waits until a sample of `sensor` ("" = of any) has come, at most `timeout`; returns the
    // number of samples heard from each sensor so far.
    std::map<std::string, uint64_t> wait_for_sensor(const std::string& sensor, std::chrono::milliseconds timeout);

    // From now on keeps the samples of `sensor`, forgetting those kept before.
    void record(const std::string& sensor);
    std::vector<FieldSample> samples() const;
    std::size_t count() const;
    // The newest sample's utime of the recorded sensor (0 before its first): what the engine
    // power diddy-ctl publishes is stamped with, as the robot stamps its own.
    int64_t newest_utime() const;
    // When the last sample of the recorded sensor came (steady clock).
    std::chrono::steady_clock::time_point last_arrival() const;

private:
    runtime::Bus& bus_;
    runtime::Bus::SubscriptionId subscription_;
    mutable std::mutex mutex_;
    std::condition_variable arrived_;
    std::map<std::string, uint64_t> heard_;  // samples per sensor
    std::string recorded_sensor_;
    bool recording_ = false;
    RecordedValues<FieldSample> recorded_;
    std::map<std::string, int64_t> newest_utime_;  // per sensor, recorded or not
};

}  // namespace diddy::ctl
