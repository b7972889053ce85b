#include "fit_verdict.hpp"
#include "magnetometer_fit.hpp"
#include "synthetic_field.hpp"

#include <catch2/catch.hpp>

#include <algorithm>

using namespace diddy::calibration;
using testing::Turn;

namespace {

MagnetometerFit fitted(const Turn& turn, bool soft_iron = true) {
    const auto fit = fit_magnetometer(testing::samples_of(turn), soft_iron);
    REQUIRE(fit);
    return *fit;
}

bool says(const FitVerdict& verdict, const std::string& words) {
    return std::any_of(verdict.problems.begin(), verdict.problems.end(),
                       [&](const std::string& problem) { return problem.find(words) != std::string::npos; });
}

}  // namespace

TEST_CASE("a full turn of a sensor with hard iron and some noise is a good fit of the offset") {
    Turn turn;
    turn.noise_ut = 0.2;
    const auto fit = fitted(turn);
    CHECK(fit.soft_iron);
    CHECK(fit.offset_x == Approx(12.0).margin(0.1));
    CHECK(fit.offset_y == Approx(-7.0).margin(0.1));
    CHECK(fit.scale_x == Approx(1.0).margin(0.01));
    CHECK(fit.radius == Approx(13.5).margin(0.1));
    CHECK(fit.rms_percent() == Approx(100.0 * 0.2 / 13.5).margin(0.5));  // 1.5 %
    CHECK(fit.coverage.swept_deg == Approx(359.0).margin(2.0));
    const auto verdict = judge_fit(fit);
    CHECK(verdict.good);
    CHECK(verdict.problems.empty());
}

TEST_CASE("with soft iron the result is the ellipse's; hard iron only, the circle's with a scale of 1") {
    Turn turn;
    turn.semi_axis_x = 15.0;
    turn.semi_axis_y = 12.0;
    const auto soft = fitted(turn);
    CHECK(soft.soft_iron);
    CHECK(soft.scale_x == Approx(0.8944).margin(1e-4));
    CHECK(soft.axis_ratio() == Approx(1.25).margin(1e-6));
    CHECK(soft.rms == Approx(0.0).margin(1e-6));
    const auto hard = fitted(turn, false);
    CHECK_FALSE(hard.soft_iron);
    CHECK_FALSE(hard.ellipse);
    CHECK(hard.scale_x == 1.0);
    CHECK(hard.scale_y == 1.0);
    CHECK(hard.axis_ratio() == 1.0);
    CHECK(hard.offset_x == Approx(hard.circle.centre_x));
    // The circle through an ellipse misses it by about a tenth of its radius.
    CHECK(hard.rms_percent() > 5.0);
}

TEST_CASE("a noisy turn is poor, and the verdict says by how much and what to do") {
    Turn turn;
    turn.noise_ut = 1.5;  // 11 % of 13.5 uT
    const auto verdict = judge_fit(fitted(turn));
    CHECK_FALSE(verdict.good);
    CHECK(says(verdict, "scatter"));
    CHECK(says(verdict, "away from steel"));
}

TEST_CASE("half a turn is poor: the samples do not cover the circle") {
    Turn turn;
    turn.to_deg = 180.0;
    turn.samples = 180;
    const auto verdict = judge_fit(fitted(turn));
    CHECK_FALSE(verdict.good);
    CHECK(says(verdict, "cover 179 deg"));
}

TEST_CASE("too few samples, too weak or too strong a field, too much soft iron: each is poor on its own") {
    Turn few;
    few.samples = 20;
    CHECK(says(judge_fit(fitted(few)), "only 20 samples"));
    Turn weak;
    weak.semi_axis_x = weak.semi_axis_y = 1.0;
    CHECK(says(judge_fit(fitted(weak)), "only 1.00 uT"));
    Turn strong;
    strong.semi_axis_x = strong.semi_axis_y = 120.0;
    CHECK(says(judge_fit(fitted(strong)), "more than the Earth's"));
    Turn bent;
    bent.semi_axis_x = 18.0;
    bent.semi_axis_y = 12.0;  // 1.5 : 1
    const auto verdict = judge_fit(fitted(bent));
    CHECK(says(verdict, "1.50 times longer than wide"));
    CHECK(verdict.problems.size() == 1);
}
