#include "ellipse_fit.hpp"
#include "synthetic_field.hpp"

#include <catch2/catch.hpp>

using namespace diddy::calibration;
using testing::Turn;

TEST_CASE("an exact ellipse gives its centre, its semi-axes and the scale back to a circle of the same area") {
    Turn turn;
    turn.semi_axis_x = 15.0;
    turn.semi_axis_y = 12.0;
    const auto ellipse = fit_axis_aligned_ellipse(testing::samples_of(turn));
    REQUIRE(ellipse);
    CHECK(ellipse->centre_x == Approx(12.0).margin(1e-6));
    CHECK(ellipse->centre_y == Approx(-7.0).margin(1e-6));
    CHECK(ellipse->semi_axis_x == Approx(15.0).margin(1e-6));
    CHECK(ellipse->semi_axis_y == Approx(12.0).margin(1e-6));
    // sqrt(15 * 12) = 13.4164; 13.4164 / 15 = 0.8944, 13.4164 / 12 = 1.1180.
    CHECK(ellipse->radius == Approx(13.4164).margin(1e-4));
    CHECK(ellipse->scale_x == Approx(0.8944).margin(1e-4));
    CHECK(ellipse->scale_y == Approx(1.1180).margin(1e-4));
    CHECK(ellipse->rms == Approx(0.0).margin(1e-6));
}

TEST_CASE("a corrected point of the ellipse lies on the circle") {
    Turn turn;
    turn.semi_axis_x = 15.0;
    turn.semi_axis_y = 12.0;
    const auto ellipse = fit_axis_aligned_ellipse(testing::samples_of(turn));
    REQUIRE(ellipse);
    const PlanePoint on_circle = corrected(*ellipse, {12.0, -7.0 + 12.0});  // the top of the ellipse
    CHECK(on_circle.x == Approx(0.0).margin(1e-6));
    CHECK(on_circle.y == Approx(ellipse->radius).margin(1e-6));
}

TEST_CASE("a noisy ellipse over a full turn gives its centre and axes within a tenth of a uT") {
    Turn turn;
    turn.semi_axis_x = 14.0;
    turn.semi_axis_y = 13.0;
    turn.noise_ut = 0.3;
    turn.seed = 7;
    const auto ellipse = fit_axis_aligned_ellipse(testing::samples_of(turn));
    REQUIRE(ellipse);
    CHECK(ellipse->centre_x == Approx(12.0).margin(0.1));
    CHECK(ellipse->centre_y == Approx(-7.0).margin(0.1));
    CHECK(ellipse->semi_axis_x == Approx(14.0).margin(0.1));
    CHECK(ellipse->semi_axis_y == Approx(13.0).margin(0.1));
    CHECK(ellipse->rms == Approx(0.3).margin(0.05));
}

TEST_CASE("a noisy circle fits as an ellipse with a scale of 1 within the noise") {
    // 0.3 uT on 13.5 uT: each axis's scale is known to about 0.3 / 13.5 * sqrt(2 / 360) = 0.2 %.
    Turn turn;
    turn.noise_ut = 0.3;
    const auto ellipse = fit_axis_aligned_ellipse(testing::samples_of(turn));
    REQUIRE(ellipse);
    CHECK(ellipse->scale_x == Approx(1.0).margin(0.01));
    CHECK(ellipse->scale_y == Approx(1.0).margin(0.01));
    CHECK(ellipse->radius == Approx(13.5).margin(0.1));
}

TEST_CASE("points that no axis-aligned ellipse fits give none") {
    CHECK_FALSE(fit_axis_aligned_ellipse(std::vector<PlanePoint>{{0, 0}, {1, 0}, {0, 1}, {1, 1}}));  // fewer than 5
    CHECK_FALSE(fit_axis_aligned_ellipse(std::vector<PlanePoint>{{0, 0}, {1, 1}, {2, 2}, {3, 3}, {4, 4}, {5, 5}}));
    CHECK_FALSE(fit_axis_aligned_ellipse(std::vector<PlanePoint>(50, PlanePoint{5.0, 5.0})));
}
