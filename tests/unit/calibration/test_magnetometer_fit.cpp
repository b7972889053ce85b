#include "fit_verdict.hpp"
#include "magnetometer_fit.hpp"
#include "synthetic_field.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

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

TEST_CASE("a full turn each way fitted together: the motors' opposite fields cancel, each turn's own fit holds its") {
    // The motors' field while turning counter-clockwise (left -P, right +P); clockwise, the opposite.
    const double field_x = 0.7;
    const double field_y = -0.6;
    Turn counter_clockwise;
    counter_clockwise.centre_x += field_x;
    counter_clockwise.centre_y += field_y;
    counter_clockwise.to_deg = 385.0;  // as diddy-ctl's turn: beyond a full turn, by how late it stopped
    counter_clockwise.samples = 385;
    Turn clockwise = counter_clockwise;
    clockwise.centre_x = 12.0 - field_x;
    clockwise.centre_y = -7.0 - field_y;
    clockwise.from_deg = 385.0;  // back the way it came, and a little less far beyond
    clockwise.to_deg = 20.0;
    clockwise.samples = 365;
    clockwise.seed = 2;

    for (const double noise : {0.0, 0.1}) {
        counter_clockwise.noise_ut = clockwise.noise_ut = noise;
        const std::vector<std::vector<PlanePoint>> turns{testing::samples_of(counter_clockwise),
                                                         testing::samples_of(clockwise)};
        for (const bool soft_iron : {true, false}) {
            INFO("noise " << noise << " uT, soft iron " << soft_iron);
            const auto both = fit_magnetometer_turns(turns, soft_iron);
            REQUIRE(both);
            // Each turn's first full revolution: 361 samples each (their first and last in one direction).
            CHECK(both->samples == Approx(722).margin(2));
            // Without noise the hard iron but for the sample each revolution has twice (its first and
            // last, 1/360 of the field): the two turns' circles, each sampled evenly, are each other's
            // mirror image through it. The noise: 0.1 uT per sample over 722 samples.
            const double margin = noise == 0.0 ? 0.003 : 0.02;
            CHECK(both->offset_x == Approx(12.0).margin(margin));
            CHECK(both->offset_y == Approx(-7.0).margin(margin));
            CHECK(both->radius == Approx(13.5).margin(0.1));
            if (soft_iron) CHECK(both->scale_x == Approx(1.0).margin(0.01));
            // All of each turn's samples around the common centre: the least of them counts.
            CHECK(both->coverage.swept_deg == Approx(364.0).margin(3.0));
            CHECK(both->coverage.largest_gap_deg < 5.0);
            CHECK(judge_fit(*both).good);

            const auto one = fit_magnetometer(turns[0], soft_iron);
            REQUIRE(one);
            CHECK(one->offset_x == Approx(12.0 + field_x).margin(margin + 1e-3));
            CHECK(one->offset_y == Approx(-7.0 + field_y).margin(margin + 1e-3));
        }
        // Every sample of both, the sectors beyond a full turn counted twice: off by some % of the field
        // (0.03 uT of 0.92 here), ten times what is left above.
        std::vector<PlanePoint> all = turns[0];
        all.insert(all.end(), turns[1].begin(), turns[1].end());
        const auto untrimmed = fit_magnetometer(all, false);
        if (noise == 0.0) CHECK(std::hypot(untrimmed->offset_x - 12.0, untrimmed->offset_y + 7.0) > 0.02);
        // And as one turn: there and back again sweeps nothing.
        CHECK(untrimmed->coverage.swept_deg < 30.0);
    }
}

TEST_CASE("turns fitted together: a turn slower one way weighs no more than the other") {
    // Twice the samples per degree clockwise (a motor slower backwards): as many of each are fitted.
    Turn counter_clockwise;
    counter_clockwise.centre_x += 0.8;
    counter_clockwise.to_deg = 370.0;
    counter_clockwise.samples = 370;
    Turn clockwise = counter_clockwise;
    clockwise.centre_x = 12.0 - 0.8;
    clockwise.from_deg = 370.0;
    clockwise.to_deg = 0.0;
    clockwise.samples = 740;
    const std::vector<std::vector<PlanePoint>> turns{testing::samples_of(counter_clockwise),
                                                     testing::samples_of(clockwise)};
    const auto both = fit_magnetometer_turns(turns, false);
    REQUIRE(both);
    CHECK(both->samples == 2 * 361);
    CHECK(both->offset_x == Approx(12.0).margin(0.005));
    CHECK(both->offset_y == Approx(-7.0).margin(0.005));
}

TEST_CASE("turns fitted together: a turn that does not go round makes the coverage poor") {
    Turn full;
    Turn half;
    half.to_deg = 180.0;
    half.samples = 180;
    const std::vector<std::vector<PlanePoint>> turns{testing::samples_of(full), testing::samples_of(half)};
    const auto fit = fit_magnetometer_turns(turns, true);
    REQUIRE(fit);
    CHECK(fit->coverage.swept_deg == Approx(179.0).margin(2.0));
    CHECK(fit->coverage.largest_gap_deg == Approx(181.0).margin(2.0));
    CHECK(says(judge_fit(*fit), "cover 179 deg"));
    const std::vector<std::vector<PlanePoint>> with_empty{testing::samples_of(full), {}};
    CHECK(fit_magnetometer_turns(with_empty, true)->coverage.swept_deg == 0.0);
    CHECK_FALSE(fit_magnetometer_turns(std::vector<std::vector<PlanePoint>>{}, true));
}
