// The XLoBorg's chips as the simulator models them: the MMA8452Q's 12-bit output and noise
// density, the MAG3110's resolution and full scale.

#include "accelerometer_chip.hpp"
#include "magnetometer_chip.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace diddy::simulator;

namespace {

constexpr double g = standard_gravity_mps2;

// The count an output lies on, checked to be a whole one.
double count_of(double mps2, int range_g) {
    const double counts = mps2 / g * accel_counts_per_g(range_g);
    REQUIRE(counts == Approx(std::round(counts)).margin(1e-9));
    return std::round(counts);
}

}  // namespace

TEST_CASE("the accelerometer's counts per g are 1024 at 2 g, 512 at 4 g and 256 at 8 g") {
    CHECK(accel_counts_per_g(2) == 1024.0);
    CHECK(accel_counts_per_g(4) == 512.0);
    CHECK(accel_counts_per_g(8) == 256.0);
    CHECK(valid_accel_range_g(0));
    CHECK_FALSE(valid_accel_range_g(1));
    CHECK_FALSE(valid_accel_range_g(16));
}

TEST_CASE("the accelerometer output steps by one count of its range and rounds to the nearest") {
    for (int range : {2, 4, 8}) {
        INFO("range " << range << " g");
        const double step = g / accel_counts_per_g(range);
        // +1 g reads exactly the counts per g.
        CHECK(quantise_acceleration_mps2({0.0, 0.0, g}, range).z() == Approx(g).epsilon(1e-15));
        CHECK(count_of(quantise_acceleration_mps2({0.0, 0.0, g}, range).z(), range) == accel_counts_per_g(range));
        // Below half a count reads 0, above it one count, and negative values mirror.
        const Eigen::Vector3d small = quantise_acceleration_mps2({0.49 * step, 0.51 * step, -0.51 * step}, range);
        CHECK(small.x() == 0.0);
        CHECK(small.y() == Approx(step).epsilon(1e-12));
        CHECK(small.z() == Approx(-step).epsilon(1e-12));
        // Every output lies on the grid.
        for (double value = -1.9 * g; value < 1.9 * g; value += 0.0137) {
            count_of(quantise_acceleration_mps2({value, 0.0, 0.0}, range).x(), range);
        }
    }
    // 1 mg per count at 2 g: the resolution the robot profiles configure.
    CHECK(g / accel_counts_per_g(2) == Approx(0.000977 * g).epsilon(1e-3));
}

TEST_CASE("the accelerometer clamps at its 12-bit range: -2048 counts and +2047") {
    for (int range : {2, 4, 8}) {
        INFO("range " << range << " g");
        const Eigen::Vector3d out = quantise_acceleration_mps2({10.0 * range * g, -10.0 * range * g, range * g}, range);
        CHECK(count_of(out.x(), range) == 2047.0);
        CHECK(count_of(out.y(), range) == -2048.0);
        CHECK(count_of(out.z(), range) == 2047.0);  // +range is one count beyond the top
        CHECK(out.y() == Approx(-range * g).epsilon(1e-12));
    }
}

TEST_CASE("range 0 leaves the acceleration as it is") {
    const Eigen::Vector3d value(0.123456789, -1e-9, 100.0);
    CHECK(quantise_acceleration_mps2(value, 0) == value);
}

TEST_CASE("the accelerometer's per-sample noise is the density over half the output rate") {
    // 99 µg/√Hz at 100 Hz: 99e-6 g * sqrt(50).
    CHECK(accel_noise_sd_mps2(99.0, 100.0) == Approx(99e-6 * g * std::sqrt(50.0)).epsilon(1e-12));
    CHECK(accel_noise_sd_mps2(99.0, 100.0) == Approx(0.006865).epsilon(1e-3));
    CHECK(accel_noise_sd_mps2(99.0, 400.0) == Approx(2.0 * accel_noise_sd_mps2(99.0, 100.0)).epsilon(1e-12));
    CHECK(accel_noise_sd_mps2(0.0, 100.0) == 0.0);
}

TEST_CASE("the magnetometer output lies on its 0.1 uT grid and clamps at its full scale") {
    const Eigen::Vector3d out = quantise_field_ut({12.34, -50.06, 0.04}, 0.1, 1000.0);
    CHECK(out.x() == Approx(12.3).margin(1e-12));
    CHECK(out.y() == Approx(-50.1).margin(1e-12));
    CHECK(out.z() == 0.0);
    const Eigen::Vector3d clamped = quantise_field_ut({1000.04, -1234.5, 999.96}, 0.1, 1000.0);
    CHECK(clamped.x() == Approx(1000.0).margin(1e-9));
    CHECK(clamped.y() == Approx(-1000.0).margin(1e-9));
    CHECK(clamped.z() == Approx(1000.0).margin(1e-9));
    // Either part alone, or neither.
    CHECK(quantise_field_ut({1500.0, 0.0, 0.0}, 0.0, 1000.0).x() == 1000.0);
    CHECK(quantise_field_ut({1500.04, 0.0, 0.0}, 0.1, 0.0).x() == Approx(1500.0).margin(1e-9));
    const Eigen::Vector3d value(0.123456789, -1e-9, 5000.0);
    CHECK(quantise_field_ut(value, 0.0, 0.0) == value);
}
