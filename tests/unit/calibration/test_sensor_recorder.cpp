// The calibrations' one recorder (apps/diddy-calibrate/sensor_recorder.hpp): fed by offer()
// as its bus handlers feed it, and on a memq:// bus through the two channels it listens to.

#include "channel_recorders.hpp"
#include "sensor_recorder.hpp"

#include <diddy/channels.hpp>
#include <diddy/measurement_t.hpp>
#include <diddy/raw_magnetometer_t.hpp>

#include <catch2/catch.hpp>

#include <chrono>
#include <map>
#include <string>

using diddy::ctl::FieldRecorder;
using diddy::ctl::MeasurementRecorder;
using diddy::ctl::SensorRecorder;
using diddy::ctl::TimedValue;
using namespace std::chrono_literals;

namespace {

std::vector<double> values_of(const SensorRecorder<TimedValue>& recorder) {
    std::vector<double> values;
    for (const auto& value : recorder.values()) values.push_back(value.value);
    return values;
}

}  // namespace

TEST_CASE("recorder: keeps nothing before record(), then only the recorded sensor's load", "[recorder]") {
    SensorRecorder<TimedValue> recorder;
    recorder.offer("mag", "bearing", 10, {10, 1.0});
    CHECK(recorder.values().empty());
    recorder.record("mag", "bearing");
    recorder.offer("mag", "bearing", 20, {20, 2.0});
    recorder.offer("mag", "field", 20, {20, 99.0});   // another load
    recorder.offer("other", "bearing", 30, {30, 98.0});  // another sensor
    recorder.offer("mag", "bearing", 40, {40, 3.0});
    CHECK(values_of(recorder) == std::vector<double>{2.0, 3.0});
}

TEST_CASE("recorder: record() forgets what it kept, stop() keeps what it has and no more", "[recorder]") {
    SensorRecorder<TimedValue> recorder;
    recorder.record("mag", "bearing");
    recorder.offer("mag", "bearing", 1, {1, 1.0});
    recorder.record("mag", "bearing");
    CHECK(recorder.values().empty());
    recorder.offer("mag", "bearing", 2, {2, 2.0});
    recorder.stop();
    recorder.offer("mag", "bearing", 3, {3, 3.0});
    CHECK(values_of(recorder) == std::vector<double>{2.0});
}

TEST_CASE("recorder: the robot's clock is the newest utime of any sensor", "[recorder]") {
    SensorRecorder<TimedValue> recorder;
    CHECK(recorder.newest_utime() == 0);
    CHECK_FALSE(recorder.wait_for_any(0ms));
    recorder.offer("accel", "x", 500, {500, 0.0});
    recorder.offer("mag", "bearing", 300, {300, 0.0});  // late: the clock does not go back
    CHECK(recorder.newest_utime() == 500);
    CHECK(recorder.wait_for_any(0ms));
}

TEST_CASE("recorder: silence is counted from the last recorded value or from record()", "[recorder]") {
    SensorRecorder<TimedValue> recorder;
    recorder.record("mag", "bearing");
    const auto recorded = recorder.last_arrival();
    recorder.offer("other", "bearing", 1, {1, 0.0});
    CHECK(recorder.last_arrival() == recorded);  // not the recorded sensor
    recorder.offer("mag", "bearing", 2, {2, 0.0});
    CHECK(recorder.last_arrival() >= recorded);
}

TEST_CASE("recorder: counts each sensor of a load, and chooses the preferred or the only one", "[recorder]") {
    SensorRecorder<TimedValue> recorder;
    recorder.offer("mag", "bearing", 1, {1, 0.0});
    recorder.offer("mag", "bearing", 2, {2, 0.0});
    recorder.offer("accel", "x", 2, {2, 0.0});
    std::map<std::string, uint64_t> heard;
    CHECK(recorder.choose_sensor("bearing", "mag", 0ms, heard) == "mag");
    CHECK(heard == std::map<std::string, uint64_t>{{"mag", 2}});
    // A magnetometer instance whose sensor is named otherwise in its config: the only one.
    CHECK(recorder.choose_sensor("bearing", "magnetometer", 0ms, heard) == "mag");
    recorder.offer("second_mag", "bearing", 3, {3, 0.0});
    CHECK_FALSE(recorder.choose_sensor("bearing", "magnetometer", 0ms, heard));
    CHECK(heard.size() == 2);
    CHECK_FALSE(recorder.choose_sensor("speed", "odometer", 0ms, heard));
    CHECK(heard.empty());
    CHECK(recorder.wait_for_sensor("x", "", 0ms) == std::map<std::string, uint64_t>{{"accel", 1}});
}

TEST_CASE("recorder: on a bus, the raw field and the measurements' loads", "[recorder]") {
    diddy::runtime::Bus bus{"memq://"};
    FieldRecorder field(bus);
    MeasurementRecorder measurements(bus);
    bus.start();
    field.record("sim_mag", FieldRecorder::kFieldLoad);
    measurements.record("magnetometer", "bearing");

    diddy::raw_magnetometer_t raw{};
    raw.utime = 1000;
    raw.sensor = "sim_mag";
    raw.field_ut[0] = 12.0;
    raw.field_ut[1] = -7.0;
    raw.field_ut[2] = -50.0;
    bus.publish(diddy::channel::raw_magnetometer, raw);
    diddy::measurement_t measurement{};
    measurement.utime = 2000;
    measurement.sensor = "magnetometer";
    measurement.loads.resize(2);
    measurement.loads[0].description = "bearing";
    measurement.loads[0].value = 271.5;
    measurement.loads[1].description = "field_x_ut";
    measurement.loads[1].value = 12.0;
    measurement.n_loads = 2;
    bus.publish(diddy::channel::measurement, measurement);

    CHECK(field.wait_for_sensor(FieldRecorder::kFieldLoad, "sim_mag", 5s) ==
          std::map<std::string, uint64_t>{{"sim_mag", 1}});
    CHECK(measurements.wait_for_sensor("field_x_ut", "magnetometer", 5s).count("magnetometer") == 1);
    const auto samples = field.values();
    REQUIRE(samples.size() == 1);
    CHECK(samples[0].utime == 1000);
    CHECK(samples[0].field_ut[1] == -7.0);
    REQUIRE(measurements.values().size() == 1);
    CHECK(measurements.values()[0].value == 271.5);
    CHECK(measurements.newest_utime() == 2000);
    bus.stop();
}
