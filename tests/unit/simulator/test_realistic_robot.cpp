// The simulated robot with the sensor profile's effects: each one where it belongs, each alone
// and the clean robot exactly as before.

#include "accelerometer_chip.hpp"
#include "accelerometer_model.hpp"
#include "magnetometer_model.hpp"
#include "mounting_tilt.hpp"
#include "saved_state.hpp"
#include "sensor_noise.hpp"
#include "settings_from_config.hpp"
#include "simulated_robot.hpp"
#include "simulator_test_helpers.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

using namespace diddy::simulator;
using diddy::simulator::test::noisy_settings;

namespace {

constexpr double g = standard_gravity_mps2;
constexpr double radians = std::numbers::pi / 180.0;

std::vector<StepOutput> drive(SimulatedRobot& robot, int steps, EnginePower power = {-100, 100}) {
    std::vector<StepOutput> outputs;
    robot.set_power(power);
    for (int step = 0; step < steps; ++step) {
        outputs.push_back(robot.observe(step));
        robot.advance();
    }
    return outputs;
}

// One sample of a robot standing where it starts, with `power` (it does not move: no advance).
StepOutput standing(SimulatedRobot& robot, EnginePower power = {0, 0}) {
    robot.set_power(power);
    return robot.observe(0);
}

}  // namespace

TEST_CASE("a clean robot read from the config publishes the pre-profile formula, bit for bit") {
    // The formula of the simulator before the profiles: the level field and acceleration, then
    // the configured bias, noise and dropout from the one generator seeded with `seed`.
    const SimulatorSettings settings = settings_from_config(diddy::Config("simulator", toml::parse(R"(
        sensors = "clean"
        mag_noise_ut = 0.5
        mag_bias_ut = [1, 0, -1]
        mag_dropout = 0.1
        accel_noise_mps2 = 0.02
        accel_dropout = 0.1
        seed = 11
    )")));
    SimulatedRobot robot(settings);
    std::mt19937_64 random(11);
    const SensorNoise magnetometer(settings.magnetometer);
    const SensorNoise accelerometer(settings.accelerometer);
    for (const EnginePower power : {EnginePower{100, 100}, EnginePower{-100, 100}, EnginePower{30, 80}}) {
        for (const StepOutput& step : drive(robot, 300, power)) {
            const auto field = magnetometer.corrupt(body_field_ut(settings.earth_field_ut, step.pose.bearing_deg), random);
            const auto acceleration = accelerometer.corrupt(body_acceleration_mps2(step.pose), random);
            REQUIRE(step.magnetic_fields_ut[0] == field);
            REQUIRE(step.acceleration_mps2 == acceleration);
        }
    }
}

TEST_CASE("a clean robot drives as the kinematics with no speed factors, bit for bit") {
    SimulatedRobot robot{SimulatorSettings{}};
    Pose pose = robot.pose();
    for (const EnginePower power : {EnginePower{100, 100}, EnginePower{-100, 100}, EnginePower{100, -100},
                                    EnginePower{40, 90}, EnginePower{0, 0}}) {
        for (int step = 0; step < 500; ++step) {
            robot.set_power(power);
            robot.advance();
            pose = integrate(pose, power, DynamicsParameters{}, 0.01);
            REQUIRE(std::memcmp(&pose, &robot.pose(), sizeof(Pose)) == 0);
        }
    }
}

TEST_CASE("a nose-up pitch leaks gravity into +x and a left-side-up roll into +y") {
    SimulatorSettings settings;
    settings.start.bearing_deg = 0.0;  // facing north: the level field is (13.5, 0, -50)
    settings.sensors.tilt = Tilt{0.0, 5.0};
    SimulatedRobot pitched(settings);
    const StepOutput nose_up = standing(pitched);
    CHECK(nose_up.acceleration_mps2->x() == Approx(g * std::sin(5.0 * radians)));
    CHECK(nose_up.acceleration_mps2->y() == Approx(0.0).margin(1e-12));
    CHECK(nose_up.acceleration_mps2->z() == Approx(g * std::cos(5.0 * radians)));
    // The magnetometer sees the Earth's field in the tilted frame too: nose up, forward points
    // up and away from the downward field, up points back, away from north.
    CHECK(nose_up.magnetic_fields_ut[0]->x() == Approx(13.5 * std::cos(5.0 * radians) - 50.0 * std::sin(5.0 * radians)));
    CHECK(nose_up.magnetic_fields_ut[0]->z() == Approx(-13.5 * std::sin(5.0 * radians) - 50.0 * std::cos(5.0 * radians)));

    settings.sensors.tilt = Tilt{3.0, 0.0};
    SimulatedRobot rolled(settings);
    const StepOutput left_up = standing(rolled);
    CHECK(left_up.acceleration_mps2->x() == Approx(0.0).margin(1e-12));
    CHECK(left_up.acceleration_mps2->y() == Approx(g * std::sin(3.0 * radians)));
    CHECK(left_up.magnetic_fields_ut[0]->y() == Approx(-50.0 * std::sin(3.0 * radians)));

    // Both: pitch first, then roll about the tilted forward axis.
    const Eigen::Vector3d both = level_to_body(Tilt{3.0, 5.0}) * Eigen::Vector3d(0.0, 0.0, g);
    CHECK(both.x() == Approx(g * std::sin(5.0 * radians)));
    CHECK(both.y() == Approx(g * std::cos(5.0 * radians) * std::sin(3.0 * radians)));
    CHECK(both.norm() == Approx(g));
}

TEST_CASE("the hard iron adds to every reading of its magnetometer, whatever the bearing") {
    SimulatorSettings settings;
    settings.magnetometers = {"sim_mag", "mag_b"};
    settings.sensors.mag_hard_iron_ut = Eigen::Vector3d(10.0, -20.0, 5.0);
    SimulatedRobot iron(settings);
    SimulatedRobot clean{SimulatorSettings{}};
    const auto with = drive(iron, 400);
    const auto without = drive(clean, 400);
    for (std::size_t i = 0; i < with.size(); ++i) {
        for (std::size_t m = 0; m < 2; ++m) {
            const Eigen::Vector3d offset = *with[i].magnetic_fields_ut[m] - *without[i].magnetic_fields_ut[0];
            REQUIRE(offset.isApprox(Eigen::Vector3d(10.0, -20.0, 5.0), 1e-12));
        }
    }
    // Drawn: each magnetometer its own, as draws() says.
    settings.sensors.mag_hard_iron_ut.reset();
    settings.sensors.mag_hard_iron_sd_ut = 50.0;
    SimulatedRobot drawn(settings);
    const StepOutput sample = standing(drawn);
    const Eigen::Vector3d truth = body_field_ut(settings.earth_field_ut, settings.start.bearing_deg);
    for (std::size_t m = 0; m < 2; ++m) {
        CHECK((*sample.magnetic_fields_ut[m] - truth).isApprox(drawn.draws().mag_hard_iron_ut[m], 1e-12));
    }
}

TEST_CASE("the motors' field follows each side's power and sign") {
    SimulatorSettings settings;
    settings.sensors.motor_field_ut = 0.5;
    SimulatedRobot robot(settings);
    const MotorField& field = robot.draws().motor_field;
    REQUIRE(field.left_ut.norm() == Approx(0.5));
    REQUIRE(field.right_ut.norm() == Approx(0.5));
    REQUIRE((field.left_ut - field.right_ut).norm() > 0.05);  // two directions

    const Eigen::Vector3d off = *standing(robot, {0, 0}).magnetic_fields_ut[0];
    CHECK(off == body_field_ut(settings.earth_field_ut, settings.start.bearing_deg));
    const auto seen = [&](EnginePower power) { return Eigen::Vector3d(*standing(robot, power).magnetic_fields_ut[0] - off); };
    CHECK(seen({100, 100}).isApprox(field.left_ut + field.right_ut, 1e-12));
    CHECK(seen({-100, -100}).isApprox(-(field.left_ut + field.right_ut), 1e-12));
    CHECK(seen({-100, 100}).isApprox(field.right_ut - field.left_ut, 1e-12));   // turning left in place
    CHECK(seen({100, -100}).isApprox(field.left_ut - field.right_ut, 1e-12));   // turning right
    CHECK(seen({50, 0}).isApprox(field.left_ut * 0.5, 1e-12));
    CHECK_FALSE(seen({100, 100}).isApprox(seen({-100, 100}), 1e-3));  // driving and turning bend it differently
    // The accelerometer does not see it.
    CHECK(*standing(robot, {100, 100}).acceleration_mps2 == *standing(robot, {0, 0}).acceleration_mps2);
}

TEST_CASE("the accelerometer's zero-g offset and its temperature drift add to its readings") {
    SimulatorSettings settings;
    settings.sensors.accel_zero_g_offset_sd_mg = {17.0, 17.0, 17.0};
    settings.sensors.accel_offset_tempco_mg_per_c = 0.15;
    settings.temperature_c = 45.0;
    SimulatedRobot robot(settings);
    const Eigen::Vector3d offset_mg = robot.draws().accel_offset_mg();
    CHECK(offset_mg != Eigen::Vector3d::Zero());
    const Eigen::Vector3d reading = *standing(robot).acceleration_mps2;
    CHECK((reading - Eigen::Vector3d(0.0, 0.0, g)).isApprox(offset_mg * g / 1000.0, 1e-9));
}

TEST_CASE("the accelerometer's noise has the standard deviation of its density over half the output rate") {
    // At rest for 20000 samples: 60000 values, so the measured deviation is within 0.3 % (one
    // standard error) of the true one; 3 % is ten of them at this fixed seed, and a formula
    // off by sqrt(2) (no halving) or by g fails by far.
    for (const double rate : {100.0, 800.0}) {
        INFO("accel_rate_hz " << rate);
        SimulatorSettings settings;
        settings.sensors.accel_noise_density_ug = 99.0;
        settings.sensors.accel_rate_hz = rate;
        settings.seed = 21;
        SimulatedRobot robot(settings);
        double sum = 0.0, squares = 0.0;
        int count = 0;
        for (const StepOutput& step : drive(robot, 20000, {0, 0})) {
            const Eigen::Vector3d error = *step.acceleration_mps2 - Eigen::Vector3d(0.0, 0.0, g);
            sum += error.sum();
            squares += error.squaredNorm();
            count += 3;
        }
        const double expected = 99e-6 * g * std::sqrt(rate / 2.0);
        CHECK(std::abs(sum / count) < 0.05 * expected);
        CHECK(std::sqrt(squares / count) == Approx(expected).epsilon(0.03));
    }
}

TEST_CASE("the chip's noise and the run's draws leave the configured noise and dropout as they were") {
    // Only the accelerometer's chip effects on: the magnetometers publish exactly what the
    // clean robot does, and the accelerometer drops out on the same samples.
    SimulatorSettings clean_settings = noisy_settings();
    clean_settings.magnetometer.dropout = 0.1;
    clean_settings.accelerometer.dropout = 0.1;
    SimulatorSettings chip_settings = clean_settings;
    chip_settings.sensors.accel_noise_density_ug = 99.0;
    chip_settings.sensors.accel_zero_g_offset_sd_mg = {17.0, 17.0, 17.0};
    chip_settings.sensors.accel_range_g = 2;
    SimulatedRobot clean(clean_settings);
    SimulatedRobot chip(chip_settings);
    const auto a = drive(clean, 1000);
    const auto b = drive(chip, 1000);
    int accel_differs = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        REQUIRE(a[i].magnetic_fields_ut == b[i].magnetic_fields_ut);
        REQUIRE(a[i].acceleration_mps2.has_value() == b[i].acceleration_mps2.has_value());
        if (a[i].acceleration_mps2) {
            // The configured 0.02 m/s² noise is the same draw: the chip adds its offset, its noise and its counts.
            const Eigen::Vector3d difference = *b[i].acceleration_mps2 - *a[i].acceleration_mps2;
            const Eigen::Vector3d offset = chip.draws().accel_offset_mg() * g / 1000.0;
            REQUIRE((difference - offset).cwiseAbs().maxCoeff() < 0.04);  // 0.007 noise and 0.005 rounding, 3 sigma
            accel_differs += difference != Eigen::Vector3d::Zero() ? 1 : 0;
        }
    }
    CHECK(accel_differs > 800);
}

TEST_CASE("the xloborg robot publishes on its chips' grids, and the same seed gives the same run") {
    SimulatorSettings settings;
    apply_sensor_profile(settings, "xloborg");
    SimulatedRobot first(settings);
    SimulatedRobot second(settings);
    const auto a = drive(first, 500, {100, 100});
    const auto b = drive(second, 500, {100, 100});
    const double count_mps2 = g / 1024.0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        REQUIRE(a[i].magnetic_fields_ut == b[i].magnetic_fields_ut);
        REQUIRE(a[i].acceleration_mps2 == b[i].acceleration_mps2);
        REQUIRE(std::memcmp(&a[i].pose, &b[i].pose, sizeof(Pose)) == 0);
        for (int axis = 0; axis < 3; ++axis) {
            const double counts = a[i].acceleration_mps2->coeff(axis) / count_mps2;
            REQUIRE(counts == Approx(std::round(counts)).margin(1e-9));
            const double tenths = a[i].magnetic_fields_ut[0]->coeff(axis) / 0.1;
            REQUIRE(tenths == Approx(std::round(tenths)).margin(1e-6));
        }
    }
    settings.seed = 2;
    SimulatedRobot other(settings);
    CHECK(drive(other, 10, {100, 100})[5].magnetic_fields_ut != a[5].magnetic_fields_ut);
}

TEST_CASE("a restored xloborg robot carries on with the same chip noise") {
    SimulatorSettings settings;
    apply_sensor_profile(settings, "xloborg");
    SimulatedRobot original(settings);
    drive(original, 123);
    SimulatedRobot restored(settings);
    restored.restore(saved_state_from_json(to_json(SavedState{original.state(), 0, std::nullopt, {}})).robot);
    const auto expected = drive(original, 200);
    const auto carried_on = drive(restored, 200);
    for (std::size_t i = 0; i < expected.size(); ++i) {
        REQUIRE(expected[i].acceleration_mps2 == carried_on[i].acceleration_mps2);
        REQUIRE(expected[i].magnetic_fields_ut == carried_on[i].magnetic_fields_ut);
        REQUIRE(std::memcmp(&expected[i].pose, &carried_on[i].pose, sizeof(Pose)) == 0);
    }
    RobotState broken = original.state();
    broken.chip_random_state = "garbage";
    CHECK_THROWS_WITH(restored.restore(broken), Catch::Contains("chip noise generator state does not parse"));
}
