// The simulated robot's sensors as several magnetometers and the fault schedule leave them:
// each sample's draws, what a fault changes and what it must leave as it was.

#include "accelerometer_model.hpp"
#include "magnetometer_model.hpp"
#include "simulated_robot.hpp"
#include "simulator_test_helpers.hpp"
#include "stepper.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

using namespace diddy::simulator;
using diddy::simulator::test::make_bias;
using diddy::simulator::test::make_fault;
using diddy::simulator::test::noisy_settings;

namespace {

// The shared noisy settings, with samples dropping out too.
SimulatorSettings dropping_settings() {
    SimulatorSettings settings = noisy_settings();
    settings.magnetometer.dropout = 0.1;
    settings.accelerometer.dropout = 0.1;
    return settings;
}

// Observes `steps` steps, turning on the spot so that the bearing and the field change.
std::vector<StepOutput> drive(SimulatedRobot& robot, int steps) {
    std::vector<StepOutput> outputs;
    robot.set_power({-100, 100});
    for (int step = 0; step < steps; ++step) {
        outputs.push_back(robot.observe(step));
        robot.advance();
    }
    return outputs;
}

std::vector<StepOutput> drive(const SimulatorSettings& settings, int steps) {
    SimulatedRobot robot(settings);
    return drive(robot, steps);
}

}  // namespace

TEST_CASE("with the one default magnetometer the samples draw as before: the magnetometer's, then the accelerometer's") {
    const SimulatorSettings settings = dropping_settings();
    REQUIRE(settings.magnetometers == std::vector<std::string>{"sim_mag"});
    std::mt19937_64 random(settings.seed);
    const SensorNoise magnetometer(settings.magnetometer);
    const SensorNoise accelerometer(settings.accelerometer);
    int dropped = 0;
    for (const StepOutput& step : drive(settings, 400)) {
        const auto field = magnetometer.corrupt(body_field_ut(settings.earth_field_ut, step.pose.bearing_deg), random);
        const auto acceleration = accelerometer.corrupt(body_acceleration_mps2(step.pose), random);
        REQUIRE(step.magnetic_fields_ut.size() == 1);
        REQUIRE(step.magnetic_fields_ut[0] == field);  // bit for bit
        REQUIRE(step.acceleration_mps2 == acceleration);
        REQUIRE(step.battery_volts == (step.battery_due ? std::optional<double>(12.0) : std::nullopt));
        dropped += field ? 0 : 1;
    }
    CHECK(dropped > 10);  // the dropout is really drawn
}

TEST_CASE("each magnetometer draws its own noise and dropout, in the order listed, before the accelerometer") {
    SimulatorSettings settings = dropping_settings();
    settings.magnetometers = {"sim_mag", "mag_b", "mag_c"};
    std::mt19937_64 random(settings.seed);
    const SensorNoise magnetometer(settings.magnetometer);
    const SensorNoise accelerometer(settings.accelerometer);
    for (const StepOutput& step : drive(settings, 200)) {
        const Eigen::Vector3d truth = body_field_ut(settings.earth_field_ut, step.pose.bearing_deg);
        REQUIRE(step.magnetic_fields_ut.size() == 3);
        for (const auto& field : step.magnetic_fields_ut) {
            REQUIRE(field == magnetometer.corrupt(truth, random));
        }
        REQUIRE(step.acceleration_mps2 == accelerometer.corrupt(body_acceleration_mps2(step.pose), random));
    }
    const StepOutput first = drive(settings, 1).front();
    REQUIRE((first.magnetic_fields_ut[0] && first.magnetic_fields_ut[1]));
    CHECK(*first.magnetic_fields_ut[0] != *first.magnetic_fields_ut[1]);  // draws of their own
}

TEST_CASE("a silent magnetometer publishes nothing until it recovers, and the other sensors stay as they were") {
    SimulatorSettings settings = dropping_settings();
    settings.magnetometers = {"sim_mag", "mag_b"};
    const auto healthy = drive(settings, 150);
    settings.faults = {make_fault(1.0, "mag_b", FaultKind::recover), make_fault(0.5, "mag_b", FaultKind::silent)};
    const auto faulty = drive(settings, 150);
    for (std::size_t i = 0; i < faulty.size(); ++i) {
        INFO("step " << i);
        const bool silent = i >= 50 && i < 100;
        REQUIRE(faulty[i].magnetic_fields_ut[0] == healthy[i].magnetic_fields_ut[0]);
        REQUIRE(faulty[i].acceleration_mps2 == healthy[i].acceleration_mps2);
        if (silent) {
            REQUIRE_FALSE(faulty[i].magnetic_fields_ut[1]);
        } else {
            REQUIRE(faulty[i].magnetic_fields_ut[1] == healthy[i].magnetic_fields_ut[1]);
        }
        REQUIRE(faulty[i].silenced_samples == (silent ? 1 : 0));
        REQUIRE(faulty[i].faults_taking_effect.size() == (i == 50 || i == 100 ? 1u : 0u));
    }
    CHECK(faulty[50].faults_taking_effect[0].kind == FaultKind::silent);
    CHECK(faulty[100].faults_taking_effect[0].kind == FaultKind::recover);
}

TEST_CASE("a stuck sensor repeats its last reading until it recovers") {
    SimulatorSettings settings = dropping_settings();
    settings.accelerometer.dropout = 0.0;
    const auto healthy = drive(settings, 90);
    settings.faults = {make_fault(0.3, "sim_accel", FaultKind::stuck), make_fault(0.6, "sim_accel", FaultKind::recover)};
    const auto faulty = drive(settings, 90);
    REQUIRE(faulty[29].acceleration_mps2 == healthy[29].acceleration_mps2);
    for (std::size_t i = 30; i < 60; ++i) {
        REQUIRE(faulty[i].acceleration_mps2 == healthy[29].acceleration_mps2);
        REQUIRE(faulty[i].magnetic_fields_ut == healthy[i].magnetic_fields_ut);
    }
    CHECK(*healthy[30].acceleration_mps2 != *healthy[29].acceleration_mps2);  // it would have changed
    for (std::size_t i = 60; i < 90; ++i) {
        REQUIRE(faulty[i].acceleration_mps2 == healthy[i].acceleration_mps2);
    }
    CHECK(faulty[40].has_all_samples());  // a stuck sensor publishes: lockstep waits for the answer
}

TEST_CASE("a bias fault adds to the readings and a noise fault replaces the configured noise") {
    SimulatorSettings settings;  // no noise configured: the readings are the truth
    const auto healthy = drive(settings, 60);
    const Fault bias = make_bias(0.2, "sim_mag", {1.0, 2.0, -3.0});
    settings.faults = {bias, make_fault(0.1, "sim_accel", FaultKind::noise, 0.05)};
    const auto faulty = drive(settings, 60);
    for (std::size_t i = 0; i < 60; ++i) {
        INFO("step " << i);
        const Eigen::Vector3d expected = *healthy[i].magnetic_fields_ut[0] + (i >= 20 ? bias.bias : Eigen::Vector3d::Zero());
        REQUIRE(faulty[i].magnetic_fields_ut[0]->isApprox(expected, 1e-12));
        if (i < 10) {
            REQUIRE(faulty[i].acceleration_mps2 == healthy[i].acceleration_mps2);
        }
    }
    double squares = 0.0;
    for (std::size_t i = 10; i < 60; ++i) {
        squares += (*faulty[i].acceleration_mps2 - *healthy[i].acceleration_mps2).squaredNorm();
    }
    const double stddev = std::sqrt(squares / (50 * 3));
    CHECK(stddev > 0.03);
    CHECK(stddev < 0.07);
}

TEST_CASE("the battery drains, sticks, recovers and goes silent as scheduled") {
    SimulatorSettings settings;
    settings.faults = {make_fault(2.0, "battery", FaultKind::drain, 0.5), make_fault(4.0, "battery", FaultKind::stuck),
                       make_fault(6.0, "battery", FaultKind::recover), make_fault(8.0, "battery", FaultKind::silent)};
    std::vector<std::optional<double>> volts;
    for (const StepOutput& step : drive(settings, 1000)) {
        if (step.battery_due) volts.push_back(step.battery_volts);
    }
    REQUIRE(volts.size() == 10);  // once a second
    CHECK(volts[0] == 12.0);
    CHECK(volts[2] == 12.0);
    CHECK(*volts[3] == Approx(11.5));
    CHECK(*volts[4] == Approx(11.5));  // stuck: the last published
    CHECK(*volts[5] == Approx(11.5));
    CHECK(*volts[6] == Approx(10.0));  // recovered: the drain went on while stuck, and stops now
    CHECK(*volts[7] == Approx(10.0));
    CHECK_FALSE(volts[8]);
    CHECK_FALSE(volts[9]);

    SimulatorSettings draining;
    draining.battery_drain_v_per_s = 2.0;
    const auto steps = drive(draining, 1000);
    CHECK(*steps[100].battery_volts == Approx(10.0));
    CHECK(*steps[900].battery_volts == 0.0);  // flat, not below 0
}

TEST_CASE("a restored robot keeps a stuck reading and does not announce the faults already in effect") {
    SimulatorSettings settings = dropping_settings();
    settings.accelerometer.dropout = 0.0;
    settings.faults = {make_fault(0.3, "sim_accel", FaultKind::stuck), make_fault(0.5, "sim_accel", FaultKind::recover)};
    SimulatedRobot original(settings);
    drive(original, 40);
    const StepOutput published = original.observe(40);  // the step the state is saved at
    SimulatedRobot restored(settings);
    restored.restore(original.state());
    for (int step = 41; step < 60; ++step) {
        original.advance();
        restored.advance();
        const StepOutput expected = original.observe(step);
        const StepOutput carried_on = restored.observe(step);
        INFO("step " << step);
        REQUIRE(carried_on.acceleration_mps2 == expected.acceleration_mps2);
        REQUIRE(carried_on.magnetic_fields_ut == expected.magnetic_fields_ut);
        REQUIRE(carried_on.faults_taking_effect.size() == expected.faults_taking_effect.size());
        if (step < 50) REQUIRE(carried_on.acceleration_mps2 == published.acceleration_mps2);  // still stuck
    }
}

TEST_CASE("lockstep waits after a step whose samples were all published but those a silent fault keeps back") {
    SimulatorSettings settings;
    settings.rate = 0.0;
    settings.magnetometers = {"sim_mag", "mag_b"};
    settings.faults = {make_fault(0.0, "mag_b", FaultKind::silent)};
    std::vector<StepOutput> published;
    Stepper stepper(settings, TimeMode::lockstep, [&](const StepOutput& step) { published.push_back(step); });
    stepper.start();
    REQUIRE(published.size() == 1);
    CHECK(published[0].has_all_samples());
    CHECK(stepper.waiting());
    CHECK(stepper.awaited_utime() == 1000000);
    CHECK(stepper.on_engine_power(1000000, 100, 100).adopted);
    CHECK(published.size() == 2);

    // Nothing published at all: nothing to wait for, the steps run on.
    settings.faults = {make_fault(0.0, "sim_mag", FaultKind::silent), make_fault(0.0, "mag_b", FaultKind::silent),
                       make_fault(0.0, "sim_accel", FaultKind::silent)};
    std::vector<StepOutput> unheard;
    Stepper silent(settings, TimeMode::lockstep, [&](const StepOutput& step) { unheard.push_back(step); });
    silent.start();
    CHECK_FALSE(silent.waiting());
    CHECK(unheard.size() == 1 + Stepper::max_steps_per_call);
    CHECK_FALSE(unheard.back().has_samples());
    CHECK(unheard.back().silenced_samples == 3);
}
