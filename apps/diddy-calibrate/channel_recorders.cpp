#include "channel_recorders.hpp"

#include <diddy/channels.hpp>
#include <diddy/measurement_t.hpp>
#include <diddy/raw_magnetometer_t.hpp>

namespace diddy::ctl {

FieldRecorder::FieldRecorder(runtime::Bus& bus) : bus_(bus) {
    subscription_ = bus_.subscribe<raw_magnetometer_t>(channel::raw_magnetometer, [this](const raw_magnetometer_t& raw) {
        offer(raw.sensor, kFieldLoad, raw.utime, {raw.utime, {raw.field_ut[0], raw.field_ut[1], raw.field_ut[2]}});
    });
}

// Before the recorder goes: unsubscribe() returns once no handler runs.
FieldRecorder::~FieldRecorder() { bus_.unsubscribe(subscription_); }

MeasurementRecorder::MeasurementRecorder(runtime::Bus& bus) : bus_(bus) {
    subscription_ = bus_.subscribe<measurement_t>(channel::measurement, [this](const measurement_t& measurement) {
        for (const auto& load : measurement.loads) {
            offer(measurement.sensor, load.description, measurement.utime, {measurement.utime, load.value});
        }
    });
}

MeasurementRecorder::~MeasurementRecorder() { bus_.unsubscribe(subscription_); }

}  // namespace diddy::ctl
