#include "synthetic_field.hpp"
#include "turn_coverage.hpp"

#include <catch2/catch.hpp>

using namespace diddy::calibration;
using testing::Turn;

TEST_CASE("a turn sampled every degree sweeps 359 degrees with gaps of 1") {
    const auto coverage = turn_coverage(testing::samples_of(Turn{}), {12.0, -7.0});
    CHECK(coverage.swept_deg == Approx(359.0).margin(1e-9));
    CHECK(coverage.largest_gap_deg == Approx(1.0).margin(1e-9));
}

TEST_CASE("a quarter turn sweeps 90 degrees and leaves 270 uncovered") {
    Turn turn;
    turn.to_deg = 90.0;
    turn.samples = 91;  // 0 to 90 in steps of 90/91: the last is just short of 90
    const auto coverage = turn_coverage(testing::samples_of(turn), {12.0, -7.0});
    CHECK(coverage.swept_deg == Approx(90.0 * 90.0 / 91.0).margin(1e-9));
    CHECK(coverage.largest_gap_deg == Approx(360.0 - 90.0 * 90.0 / 91.0).margin(1e-9));
}

TEST_CASE("two turns sweep 720 degrees, and clockwise counts as much as counter-clockwise") {
    Turn turn;
    turn.from_deg = 720.0;
    turn.to_deg = 0.0;
    turn.samples = 720;
    CHECK(turn_coverage(testing::samples_of(turn), {12.0, -7.0}).swept_deg == Approx(719.0).margin(1e-9));
}

TEST_CASE("jitter back and forth cancels: only the net turn counts") {
    // 0, 20, 10, 30, 20, 40: net 40 degrees although the steps add up to 100.
    std::vector<PlanePoint> points;
    for (double degrees : {0.0, 20.0, 10.0, 30.0, 20.0, 40.0}) {
        const double angle = degrees * std::numbers::pi / 180.0;
        points.push_back({std::cos(angle), std::sin(angle)});
    }
    CHECK(turn_coverage(points, {0.0, 0.0}).swept_deg == Approx(40.0).margin(1e-9));
}

TEST_CASE("seen from a point outside the circle, a full turn sweeps nothing") {
    // Why the centre must be the fit's: from the uncalibrated origin (outside this circle,
    // 13.9 uT from its centre, the radius 13.5) the robot seems never to have turned.
    CHECK(turn_coverage(testing::samples_of(Turn{}), {0.0, 0.0}).swept_deg == Approx(0.0).margin(1.5));
}

TEST_CASE("fewer than two samples cover nothing") {
    CHECK(turn_coverage(std::vector<PlanePoint>{}, {0.0, 0.0}).largest_gap_deg == 360.0);
    CHECK(turn_coverage(std::vector<PlanePoint>{{1.0, 0.0}}, {0.0, 0.0}).swept_deg == 0.0);
}

TEST_CASE("the samples it takes to sweep a full turn: either way, net of jitter, all when they never do") {
    Turn turn;  // every degree from 0
    turn.to_deg = 400.0;
    turn.samples = 400;
    CHECK(samples_to_sweep(testing::samples_of(turn), {12.0, -7.0}, 360.0) == 361);  // 0 to 360 inclusive
    Turn back;
    back.from_deg = 400.0;
    back.to_deg = 0.0;
    back.samples = 400;
    CHECK(samples_to_sweep(testing::samples_of(back), {12.0, -7.0}, 360.0) == 361);
    CHECK(samples_to_sweep(testing::samples_of(Turn{}), {12.0, -7.0}, 360.0) == 360);  // 359 deg: all
    std::vector<PlanePoint> points;
    for (double degrees : {0.0, 20.0, 10.0, 30.0, 20.0, 40.0}) {
        const double angle = degrees * std::numbers::pi / 180.0;
        points.push_back({std::cos(angle), std::sin(angle)});
    }
    CHECK(samples_to_sweep(points, {0.0, 0.0}, 25.0) == 4);  // 20 at the second, 10 at the third
    CHECK(samples_to_sweep(std::vector<PlanePoint>{}, {0.0, 0.0}, 360.0) == 0);
}
