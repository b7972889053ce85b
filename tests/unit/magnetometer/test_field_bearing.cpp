// The magnetometer's conversion (field_bearing.hpp): compass bearing of the calibrated
// horizontal field, the declination added, none where the field gives no direction.

#include "field_bearing.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using diddy::calibration::MagnetometerCalibration;
using diddy::magnetometer::field_bearing_deg;

TEST_CASE("field bearing: compass convention from the body-frame field", "[field bearing]") {
    const MagnetometerCalibration none;
    CHECK(*field_bearing_deg(none, 13.5, 0.0) == Approx(0.0));     // field along x: facing north
    CHECK(*field_bearing_deg(none, 0.0, 13.5) == Approx(90.0));
    CHECK(*field_bearing_deg(none, -13.5, 0.0) == Approx(180.0));
    CHECK(*field_bearing_deg(none, 0.0, -13.5) == Approx(270.0));  // wrapped into [0, 360)
}

TEST_CASE("field bearing: the offset and scale first, then the declination", "[field bearing]") {
    MagnetometerCalibration calibration;
    calibration.offset_ut = {10.0, -5.0, 0.0};
    calibration.scale = {2.0, 2.0, 1.0};
    CHECK(*field_bearing_deg(calibration, 10.0, 1.0) == Approx(90.0));
    CHECK(*field_bearing_deg(calibration, 12.0, -5.0, 3.5) == Approx(3.5));
    CHECK(*field_bearing_deg(calibration, 12.0, -5.0, -10.0) == Approx(350.0));
}

TEST_CASE("field bearing: none for a field with no direction", "[field bearing]") {
    const MagnetometerCalibration none;
    CHECK_FALSE(field_bearing_deg(none, 0.0, 0.0));
    CHECK_FALSE(field_bearing_deg(none, std::numeric_limits<double>::quiet_NaN(), 1.0));
    CHECK_FALSE(field_bearing_deg(none, 1.0, std::numeric_limits<double>::infinity()));
}
