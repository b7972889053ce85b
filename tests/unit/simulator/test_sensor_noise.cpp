#include "sensor_noise.hpp"
#include "simulated_robot.hpp"
#include "simulator_test_helpers.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

using namespace diddy::simulator;
using diddy::simulator::test::noisy_settings;

namespace {

const Eigen::Vector3d truth(1.0, -2.0, 3.0);

std::vector<std::optional<Eigen::Vector3d>> readings(const NoiseParameters& parameters, uint64_t seed, int count) {
    std::mt19937_64 random(seed);
    const SensorNoise noise(parameters);
    std::vector<std::optional<Eigen::Vector3d>> out;
    for (int i = 0; i < count; ++i) {
        out.push_back(noise.corrupt(truth, random));
    }
    return out;
}

std::vector<StepOutput> drive(SimulatedRobot& robot, int steps) {
    std::vector<StepOutput> outputs;
    robot.set_power({100, 100});
    for (int step = 0; step < steps; ++step) {
        outputs.push_back(robot.observe(step));
        robot.advance();
    }
    return outputs;
}

}  // namespace

TEST_CASE("without noise a reading is the truth plus the bias exactly") {
    const auto out = readings({0.0, Eigen::Vector3d(0.5, 0.25, -1.0), 0.0}, 1, 100);
    for (const auto& reading : out) {
        REQUIRE(reading.has_value());
        REQUIRE(*reading == truth + Eigen::Vector3d(0.5, 0.25, -1.0));
    }
}

TEST_CASE("noise with a fixed seed repeats exactly and another seed differs") {
    const NoiseParameters parameters{0.3, Eigen::Vector3d::Zero(), 0.1};
    const auto first = readings(parameters, 42, 1000);
    const auto again = readings(parameters, 42, 1000);
    const auto other = readings(parameters, 43, 1000);
    CHECK(first == again);
    CHECK(first != other);
}

TEST_CASE("the noise has zero mean and the configured standard deviation") {
    const double stddev = 0.3;
    const auto out = readings({stddev, Eigen::Vector3d::Zero(), 0.0}, 5, 20000);
    double sum = 0.0;
    double sum_of_squares = 0.0;
    for (const auto& reading : out) {
        const Eigen::Vector3d error = *reading - truth;
        sum += error.sum();
        sum_of_squares += error.squaredNorm();
    }
    const double n = 3.0 * static_cast<double>(out.size());
    CHECK(std::abs(sum / n) < 0.01);
    CHECK(std::sqrt(sum_of_squares / n) == Approx(stddev).epsilon(0.02));
}

TEST_CASE("the dropout rate is roughly the configured probability") {
    for (double dropout : {0.0, 0.05, 0.3}) {
        INFO("dropout " << dropout);
        const auto out = readings({0.0, Eigen::Vector3d::Zero(), dropout}, 9, 20000);
        int dropped = 0;
        for (const auto& reading : out) {
            dropped += reading.has_value() ? 0 : 1;
        }
        const double rate = dropped / 20000.0;
        CHECK(std::abs(rate - dropout) < 0.01);
    }
}

TEST_CASE("dropout does not shift the noise of the samples that are published") {
    const auto kept = readings({0.3, Eigen::Vector3d::Zero(), 0.0}, 11, 500);
    const auto some_dropped = readings({0.3, Eigen::Vector3d::Zero(), 0.4}, 11, 500);
    int published = 0;
    for (std::size_t i = 0; i < kept.size(); ++i) {
        if (some_dropped[i]) {
            ++published;
            REQUIRE(*some_dropped[i] == *kept[i]);
        }
    }
    CHECK(published > 200);
    CHECK(published < 400);
}

TEST_CASE("two simulated robots with the same seed publish identical noisy samples") {
    SimulatedRobot first(noisy_settings());
    SimulatedRobot second(noisy_settings());
    const auto a = drive(first, 300);
    const auto b = drive(second, 300);
    for (std::size_t i = 0; i < a.size(); ++i) {
        REQUIRE(a[i].magnetic_fields_ut == b[i].magnetic_fields_ut);
        REQUIRE(a[i].acceleration_mps2 == b[i].acceleration_mps2);
    }
    CHECK(*a[5].magnetic_fields_ut[0] != *a[6].magnetic_fields_ut[0]);  // the noise is really there
}

TEST_CASE("a robot restored from a saved state carries on with the same noise") {
    SimulatedRobot original(noisy_settings());
    drive(original, 123);
    SimulatedRobot restored(noisy_settings());
    restored.restore(original.state());
    const auto expected = drive(original, 50);
    const auto carried_on = drive(restored, 50);
    for (std::size_t i = 0; i < expected.size(); ++i) {
        REQUIRE(expected[i].pose.x_m == carried_on[i].pose.x_m);
        REQUIRE(expected[i].magnetic_fields_ut == carried_on[i].magnetic_fields_ut);
        REQUIRE(expected[i].acceleration_mps2 == carried_on[i].acceleration_mps2);
    }
}
