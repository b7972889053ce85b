// A step's raw samples as the simulator publishes them (raw_sample_messages.hpp): each
// magnetometer by its configured name with the chips' temperature, the accelerometer as
// accelerometer_name; none for a sample the step does not have.

#include "fault_schedule.hpp"
#include "raw_sample_messages.hpp"

#include <catch2/catch.hpp>

using namespace diddy::simulator;

TEST_CASE("raw sample messages: the step's fields and acceleration, stamped with its utime", "[raw samples]") {
    SimulatorSettings settings;
    settings.magnetometers = {"front", "back"};
    settings.temperature_c = 31.5;
    StepOutput step;
    step.utime = 1'230'000;
    step.magnetic_fields_ut = {Eigen::Vector3d(13.5, -2.0, 40.0), std::nullopt};
    step.acceleration_mps2 = Eigen::Vector3d(0.25, 0.0, 9.81);

    const auto front = raw_magnetometer_message(step, 0, settings);
    REQUIRE(front);
    CHECK(front->utime == 1'230'000);
    CHECK(front->sensor == "front");
    CHECK(front->field_ut[0] == 13.5);
    CHECK(front->field_ut[1] == -2.0);
    CHECK(front->field_ut[2] == 40.0);
    CHECK(front->temperature_c == 31.5);
    CHECK_FALSE(raw_magnetometer_message(step, 1, settings));  // not due, dropped or silenced

    const auto acceleration = raw_accelerometer_message(step);
    REQUIRE(acceleration);
    CHECK(acceleration->utime == 1'230'000);
    CHECK(acceleration->sensor == accelerometer_name);
    CHECK(acceleration->accel_mps2[0] == 0.25);
    CHECK(acceleration->accel_mps2[2] == 9.81);

    step.acceleration_mps2.reset();
    CHECK_FALSE(raw_accelerometer_message(step));
}
