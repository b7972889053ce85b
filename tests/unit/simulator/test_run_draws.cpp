// What is drawn once per run: from the seed alone, the same for the same seed, its own stream.

#include "run_draws.hpp"
#include "simulated_robot.hpp"
#include "simulator_settings.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>

using namespace diddy::simulator;

namespace {

SimulatorSettings xloborg(uint64_t seed) {
    SimulatorSettings settings;
    apply_sensor_profile(settings, "xloborg");
    settings.seed = seed;
    return settings;
}

bool same(const RunDraws& a, const RunDraws& b) {
    return a.accel_zero_g_offset_mg == b.accel_zero_g_offset_mg &&
           a.accel_temperature_offset_mg == b.accel_temperature_offset_mg && a.tilt.roll_deg == b.tilt.roll_deg &&
           a.tilt.pitch_deg == b.tilt.pitch_deg && a.mag_hard_iron_ut == b.mag_hard_iron_ut &&
           a.motor_field.left_ut == b.motor_field.left_ut && a.motor_field.right_ut == b.motor_field.right_ut &&
           a.speed_factors.left == b.speed_factors.left && a.speed_factors.right == b.speed_factors.right;
}

}  // namespace

TEST_CASE("a clean run draws nothing: no offset, level, no hard iron or motor field, equal motors") {
    const RunDraws draws = draw_run(SimulatorSettings{});
    CHECK(draws.accel_offset_mg() == Eigen::Vector3d::Zero());
    CHECK(draws.tilt.level());
    REQUIRE(draws.mag_hard_iron_ut.size() == 1);
    CHECK(draws.mag_hard_iron_ut[0] == Eigen::Vector3d::Zero());
    CHECK(draws.motor_field.none());
    CHECK(draws.speed_factors.left == 1.0);
    CHECK(draws.speed_factors.right == 1.0);
    CHECK(describe(draws, {"sim_mag"}) ==
          "this run: accelerometer zero-g offset (0.00, 0.00, 0.00) mg, tilt roll 0.000 pitch 0.000 deg, hard iron "
          "sim_mag (0.00, 0.00, 0.00) \u00b5T, motor field at full power left (0.000, 0.000, 0.000) right (0.000, "
          "0.000, 0.000) \u00b5T, motor speed factors left 1.0000 right 1.0000");
}

TEST_CASE("the same seed draws the same run and another seed another") {
    const RunDraws first = draw_run(xloborg(1));
    CHECK(same(first, draw_run(xloborg(1))));
    CHECK(same(SimulatedRobot(xloborg(1)).draws(), first));
    const RunDraws other = draw_run(xloborg(2));
    CHECK_FALSE(same(first, other));
    CHECK(first.accel_zero_g_offset_mg != other.accel_zero_g_offset_mg);
    CHECK(first.tilt.roll_deg != other.tilt.roll_deg);
    CHECK(first.mag_hard_iron_ut != other.mag_hard_iron_ut);
    CHECK(first.speed_factors.left != other.speed_factors.left);
}

TEST_CASE("the draws have the profile's sizes") {
    double offset_squares = 0.0, tilt_squares = 0.0, iron_squares = 0.0, factor_squares = 0.0;
    const int runs = 400;
    for (int seed = 1; seed <= runs; ++seed) {
        const RunDraws draws = draw_run(xloborg(static_cast<uint64_t>(seed)));
        offset_squares += draws.accel_zero_g_offset_mg.squaredNorm() / 3.0;
        tilt_squares += (draws.tilt.roll_deg * draws.tilt.roll_deg + draws.tilt.pitch_deg * draws.tilt.pitch_deg) / 2.0;
        iron_squares += draws.mag_hard_iron_ut[0].squaredNorm() / 3.0;
        factor_squares += (std::pow(draws.speed_factors.left - 1.0, 2) + std::pow(draws.speed_factors.right - 1.0, 2)) / 2.0;
        // At 20 °C, 5 °C below the reference: 0.75 mg, its sign drawn per axis.
        for (int axis = 0; axis < 3; ++axis) REQUIRE(std::abs(draws.accel_temperature_offset_mg[axis]) == Approx(0.75));
        REQUIRE(draws.motor_field.left_ut.norm() == Approx(0.5));
        REQUIRE(draws.motor_field.right_ut.norm() == Approx(0.5));
    }
    // 1200, 800, 1200 and 800 squares: a wrong scale (twice or half) is far outside 15 %.
    CHECK(std::sqrt(offset_squares / runs) == Approx(17.0).epsilon(0.15));
    CHECK(std::sqrt(tilt_squares / runs) == Approx(1.0).epsilon(0.15));
    CHECK(std::sqrt(iron_squares / runs) == Approx(50.0).epsilon(0.15));
    CHECK(std::sqrt(factor_squares / runs) == Approx(0.02).epsilon(0.15));
}

TEST_CASE("the temperature drift is the tempco times the distance from 25 degrees") {
    SimulatorSettings settings = xloborg(3);
    settings.temperature_c = 25.0;
    CHECK(draw_run(settings).accel_temperature_offset_mg == Eigen::Vector3d::Zero());
    settings.temperature_c = 45.0;
    const RunDraws hot = draw_run(settings);
    for (int axis = 0; axis < 3; ++axis) CHECK(std::abs(hot.accel_temperature_offset_mg[axis]) == Approx(3.0));
    CHECK(hot.accel_offset_mg() == hot.accel_zero_g_offset_mg + hot.accel_temperature_offset_mg);
}

TEST_CASE("explicit values replace the draws, and turning one effect on leaves the others' draws as they were") {
    SimulatorSettings settings = xloborg(5);
    const RunDraws drawn = draw_run(settings);
    settings.sensors.tilt = Tilt{2.0, -1.0};
    settings.sensors.mag_hard_iron_ut = Eigen::Vector3d(10.0, -20.0, 5.0);
    settings.sensors.motor_speed_factors = SpeedFactors{1.05, 0.95};
    settings.magnetometers = {"sim_mag", "mag_b"};
    const RunDraws given = draw_run(settings);
    CHECK(given.tilt.roll_deg == 2.0);
    CHECK(given.tilt.pitch_deg == -1.0);
    CHECK(given.mag_hard_iron_ut == std::vector<Eigen::Vector3d>{{10.0, -20.0, 5.0}, {10.0, -20.0, 5.0}});
    CHECK(given.speed_factors.left == 1.05);
    CHECK(given.speed_factors.right == 0.95);
    CHECK(given.accel_zero_g_offset_mg == drawn.accel_zero_g_offset_mg);
    CHECK(given.motor_field.left_ut == drawn.motor_field.left_ut);

    // Only the hard iron on: the same hard iron as with the whole profile.
    SimulatorSettings iron_only;
    iron_only.seed = 5;
    iron_only.sensors.mag_hard_iron_sd_ut = 50.0;
    CHECK(draw_run(iron_only).mag_hard_iron_ut == drawn.mag_hard_iron_ut);
    CHECK(draw_run(iron_only).tilt.level());

    // Each magnetometer its own hard iron.
    settings.sensors.mag_hard_iron_ut.reset();
    const RunDraws two = draw_run(settings);
    REQUIRE(two.mag_hard_iron_ut.size() == 2);
    CHECK(two.mag_hard_iron_ut[0] == drawn.mag_hard_iron_ut[0]);
    CHECK(two.mag_hard_iron_ut[1] != two.mag_hard_iron_ut[0]);
    CHECK_THAT(describe(two, settings.magnetometers),
               Catch::Contains(", hard iron sim_mag (") && Catch::Contains(", hard iron mag_b ("));
}
