#include "circle_fit.hpp"
#include "synthetic_field.hpp"

#include <catch2/catch.hpp>

using namespace diddy::calibration;
using testing::Turn;

TEST_CASE("a circle through four exact points is found exactly") {
    const std::vector<PlanePoint> points = {{25.5, -7.0}, {12.0, 6.5}, {-1.5, -7.0}, {12.0, -20.5}};
    const auto circle = fit_circle(points);
    REQUIRE(circle);
    CHECK(circle->centre_x == Approx(12.0).margin(1e-9));
    CHECK(circle->centre_y == Approx(-7.0).margin(1e-9));
    CHECK(circle->radius == Approx(13.5).margin(1e-9));
    CHECK(circle->rms == Approx(0.0).margin(1e-9));
}

TEST_CASE("three points make one circle: (0,0), (2,0), (0,2) lie on the circle about (1,1) of radius sqrt 2") {
    const std::vector<PlanePoint> points = {{0.0, 0.0}, {2.0, 0.0}, {0.0, 2.0}};
    const auto circle = fit_circle(points);
    REQUIRE(circle);
    CHECK(circle->centre_x == Approx(1.0).margin(1e-9));
    CHECK(circle->centre_y == Approx(1.0).margin(1e-9));
    CHECK(circle->radius == Approx(std::sqrt(2.0)).margin(1e-9));
}

TEST_CASE("a full noisy turn gives the centre within a few standard errors and the noise as the rms") {
    // 360 samples with 0.3 uT per axis: the centre's standard error is 0.3 * sqrt(2 / 360) =
    // 0.022 uT; the distances from the circle scatter by the noise along the radius, 0.3 uT.
    Turn turn;
    turn.noise_ut = 0.3;
    const auto circle = fit_circle(testing::samples_of(turn));
    REQUIRE(circle);
    CHECK(circle->centre_x == Approx(12.0).margin(0.1));
    CHECK(circle->centre_y == Approx(-7.0).margin(0.1));
    CHECK(circle->radius == Approx(13.5).margin(0.1));
    CHECK(circle->rms == Approx(0.3).margin(0.05));
}

TEST_CASE("on a third of a turn the geometric fit still finds the centre, where the algebraic one falls short") {
    // 120 degrees with 0.2 uT of noise: the arc pins the centre much less than a full turn
    // (about 0.2 uT of standard error here), but without the algebraic fit's pull inwards.
    Turn turn;
    turn.from_deg = 30.0;
    turn.to_deg = 150.0;
    turn.samples = 200;
    turn.noise_ut = 0.2;
    const auto circle = fit_circle(testing::samples_of(turn));
    REQUIRE(circle);
    CHECK(circle->centre_x == Approx(12.0).margin(0.5));
    CHECK(circle->centre_y == Approx(-7.0).margin(0.5));
    CHECK(circle->radius == Approx(13.5).margin(0.5));
}

TEST_CASE("points that no circle fits give none") {
    CHECK_FALSE(fit_circle(std::vector<PlanePoint>{}));
    CHECK_FALSE(fit_circle(std::vector<PlanePoint>{{1.0, 2.0}, {3.0, 4.0}}));
    CHECK_FALSE(fit_circle(std::vector<PlanePoint>{{0.0, 0.0}, {1.0, 1.0}, {2.0, 2.0}, {3.0, 3.0}}));  // a line
    CHECK_FALSE(fit_circle(std::vector<PlanePoint>(50, PlanePoint{5.0, 5.0})));  // a robot that did not turn
}

TEST_CASE("a robot standing still gives a cloud, and a circle through it scatters more than a tenth of its radius") {
    // What diddy-ctl calibrate's running fit waits for before it counts the turn: seen from the
    // centre of a circle fitted through a cloud, the noise winds round as if the robot turned.
    Turn still;
    still.from_deg = still.to_deg = 90.0;  // every sample at the top of the circle
    still.samples = 140;
    still.noise_ut = 1.5;
    const auto points = testing::samples_of(still);
    const auto circle = fit_circle(points);
    REQUIRE(circle);
    CHECK(circle->rms > 0.1 * circle->radius);
}
