#include "magnetometer_model.hpp"

#include <Eigen/LU>
#include <diddy/bearing.hpp>
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

using namespace diddy::simulator;

namespace {

const Eigen::Vector3d earth_field(0.0, 13.5, -50.0);  // the default [east, north, up]

// What the magnetometer component computes from a raw sample.
double bearing_from(const Eigen::Vector3d& body_field) {
    return diddy::wrap_bearing_deg(std::atan2(body_field.y(), body_field.x()) * 180.0 / std::numbers::pi);
}

double circular_difference_deg(double a, double b) {
    return std::abs(diddy::turn_between_deg(b, a));
}

}  // namespace

TEST_CASE("atan2 of the body field gives the bearing all around the circle") {
    for (double bearing = 0.0; bearing < 360.0; bearing += 0.25) {
        INFO("bearing " << bearing);
        const Eigen::Vector3d field = body_field_ut(earth_field, bearing);
        REQUIRE(circular_difference_deg(bearing_from(field), bearing) < 1e-9);
    }
}

TEST_CASE("the body field keeps the magnitude of the Earth field and its vertical component") {
    for (double bearing : {0.0, 17.5, 90.0, 133.3, 180.0, 271.0, 359.9}) {
        INFO("bearing " << bearing);
        const Eigen::Vector3d field = body_field_ut(earth_field, bearing);
        CHECK(field.norm() == Approx(earth_field.norm()).epsilon(1e-14));
        CHECK(field.z() == -50.0);
    }
}

TEST_CASE("facing north the field is ahead and facing east it is on the left") {
    const Eigen::Vector3d north = body_field_ut(earth_field, 0.0);
    CHECK(north.x() == Approx(13.5));
    CHECK(north.y() == Approx(0.0).margin(1e-12));
    const Eigen::Vector3d east = body_field_ut(earth_field, 90.0);  // body y is left: north is on the left
    CHECK(east.x() == Approx(0.0).margin(1e-12));
    CHECK(east.y() == Approx(13.5));
    const Eigen::Vector3d west = body_field_ut(earth_field, 270.0);
    CHECK(west.y() == Approx(-13.5));
}

TEST_CASE("an east component of the field shifts the reading by the declination") {
    const Eigen::Vector3d declined(5.0, 13.5, -50.0);
    const double declination = std::atan2(5.0, 13.5) * 180.0 / std::numbers::pi;
    for (double bearing : {0.0, 45.0, 200.0}) {
        const double expected = diddy::wrap_bearing_deg(bearing - declination);
        CHECK(circular_difference_deg(bearing_from(body_field_ut(declined, bearing)), expected) < 1e-9);
    }
}

TEST_CASE("world_to_body is a proper rotation") {
    for (double bearing : {0.0, 33.0, 90.0, 250.0}) {
        const Eigen::Matrix3d rotation = world_to_body(bearing);
        CHECK((rotation * rotation.transpose() - Eigen::Matrix3d::Identity()).norm() < 1e-14);
        CHECK(rotation.determinant() == Approx(1.0));
    }
}
