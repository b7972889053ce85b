// The accelerometer's conversion (acceleration.hpp): the offset removed, breaking below the
// threshold, none for a reading that is not finite.

#include "acceleration.hpp"

#include <catch2/catch.hpp>

#include <limits>

using diddy::accelerometer::acceleration_of;
using diddy::accelerometer::AccelerometerSettings;

TEST_CASE("acceleration: the offset removed on every axis", "[acceleration]") {
    AccelerometerSettings settings;
    settings.offset_mps2 = {0.1, -0.2, 0.3};
    const double raw[3] = {0.6, 0.3, 9.81};
    const auto acceleration = acceleration_of(raw, settings);
    REQUIRE(acceleration);
    CHECK(acceleration->x == Approx(0.5));
    CHECK(acceleration->y == Approx(0.5));
    CHECK(acceleration->z == Approx(9.51));
    CHECK(acceleration->breaking == 0.0);
}

TEST_CASE("acceleration: breaking while x is below the threshold", "[acceleration]") {
    const AccelerometerSettings defaults;
    const double slowing[3] = {-0.01, 0.0, 9.81};
    const double at_threshold[3] = {defaults.breaking_below_mps2, 0.0, 9.81};
    CHECK(acceleration_of(slowing, defaults)->breaking == 1.0);
    CHECK(acceleration_of(at_threshold, defaults)->breaking == 0.0);  // below, not at
}

TEST_CASE("acceleration: none for a reading that is not finite", "[acceleration]") {
    const double raw[3] = {0.0, std::numeric_limits<double>::quiet_NaN(), 9.81};
    CHECK_FALSE(acceleration_of(raw, AccelerometerSettings{}));
}
