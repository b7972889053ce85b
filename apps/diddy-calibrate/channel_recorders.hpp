#pragma once
// The recorder (sensor_recorder.hpp) on the two channels the calibrations listen to:
// DIDDY_RAW_MAG's field samples for calibrate magnetometer (one load, kFieldLoad), and
// DIDDY_MEASUREMENT's loads for calibrate rotation and speed (the magnetometer's bearings, the
// accelerometer's x). They only subscribe it to the bus and unsubscribe it before it goes.

#include "sensor_recorder.hpp"

#include "bus.hpp"

#include <cstdint>

namespace diddy::ctl {

struct FieldSample {
    int64_t utime = 0;
    double field_ut[3] = {0.0, 0.0, 0.0};  // body frame
};

struct TimedValue {
    int64_t utime = 0;
    double value = 0.0;
};

class FieldRecorder : public SensorRecorder<FieldSample> {
public:
    // The one load of a raw magnetometer sample: its field.
    static constexpr const char* kFieldLoad = "field_ut";

    explicit FieldRecorder(runtime::Bus& bus);
    ~FieldRecorder();

private:
    runtime::Bus& bus_;
    runtime::Bus::SubscriptionId subscription_;
};

class MeasurementRecorder : public SensorRecorder<TimedValue> {
public:
    explicit MeasurementRecorder(runtime::Bus& bus);
    ~MeasurementRecorder();

private:
    runtime::Bus& bus_;
    runtime::Bus::SubscriptionId subscription_;
};

}  // namespace diddy::ctl
