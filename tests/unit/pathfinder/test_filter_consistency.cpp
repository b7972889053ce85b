// The fused estimator against the truth, over seeded closed-loop runs of the navigation
// (bench/navigation's navigation_trial: the simulator's logic, the sensor components' and the
// pathfinder's, in lockstep), built as diddy-nav-bench builds them: settings_from_config of a
// TOML text for [simulator] and [pathfinder].
//
// Consistency (NEES): if the filter's covariance P is right, the position error e = truth -
// estimate at a given time has e^T P^-1 e ~ chi-square with 2 degrees of freedom, mean 2. The
// sum over N independent runs is chi-square with 2N: for N = 20, 99 % of the time between
// 20.707 and 66.766 (the 0.5 % and 99.5 % quantiles of chi-square(40)), so the mean over the runs
// lies in [1.0353, 3.3383]. Below, P is too wide (the filter is needlessly unsure); above, too
// narrow (it claims more than it knows, and the navigator's `uncertain` would not warn).
//
// The simulator is chosen so that its errors are ones the filter models, with the sizes the
// filter assumes (the full "xloborg" profile, two values set to the filter's, and the start):
// - sensors = "xloborg": the MMA8452Q's zero-g offset, temperature drift, noise and 1 mg steps
//   and the chassis's tilt (a constant x bias: the filter's bias state, learnt standing); the
//   MAG3110's noise and 0.1 uT steps, its hard iron (calibrated out before the run, turning both
//   ways, as a user does) and the motors' field at it (the filter's four field states); two
//   motors whose speeds differ (the speed scale; the drift while driving is what the compass sees).
// - motor_speed_sd = speed_scale_sd * sqrt(2): the common speed factor (left + right) / 2 then
//   has the filter's speed_scale_sd.
// - the true start is drawn around (1, 1) with the filter's start_position_sd_m (the simulator
//   would otherwise start exactly where the filter believes, and e^T P^-1 e would be 0 at first).
// - the filter's slip_sd_m = 0: the simulated wheels do not slip. With the default 0.002 m/sqrt(s)
//   the mean NEES falls below the bound while driving (0.74 at 20 s, 0.77 at 30 s, 0.82 at 40 s:
//   P grows by a slip the simulator does not have), and is 1.35 at the arrival.

#include "navigation_trial.hpp"
#include "pathfinder_config.hpp"
#include "settings_from_config.hpp"  // the simulator's

#include <catch2/catch.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>

using diddy::navigation::TrialResult;
using diddy::navigation::TrialSettings;

namespace {

diddy::Config config_of(const std::string& section, const std::string& text) {
    return diddy::Config(section, toml::parse(text));
}

std::string number(double value) {
    char text[40];
    std::snprintf(text, sizeof text, "%.17e", value);
    return text;
}

// A standard normal from the generator's bits (Box-Muller): the same on every standard library.
double normal(std::mt19937_64& random) {
    const double u1 = (static_cast<double>(random() >> 11) + 1.0) * 0x1.0p-53;  // (0, 1]
    const double u2 = static_cast<double>(random() >> 11) * 0x1.0p-53;
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

TrialSettings consistent_trial(uint64_t seed) {
    std::mt19937_64 random(1'000 + seed);
    TrialSettings trial;
    trial.pathfinder = diddy::pathfinder::settings_from_config(config_of("pathfinder", "estimator = \"fused\"\n")).logic;
    trial.pathfinder.estimator.fused.slip_sd_m = 0.0;
    const diddy::pathfinder::FusedSettings& filter = trial.pathfinder.estimator.fused;
    const double start_x = 1.0 + filter.start_position_sd_m * normal(random);
    const double start_y = 1.0 + filter.start_position_sd_m * normal(random);
    trial.simulator = diddy::simulator::settings_from_config(config_of(
        "simulator", "sensors = \"xloborg\"\nseed = " + std::to_string(seed) +
                         "\nmotor_speed_sd = " + number(filter.speed_scale_sd * std::sqrt(2.0)) +
                         "\nstart_x = " + number(start_x) + "\nstart_y = " + number(start_y) + "\n"));
    trial.route = {{2.5, 3.5}};  // the prototype run: (1, 1) facing east to (2.5, 3.5)
    trial.trajectory_every = 1;  // every step, so that the last point is where the robot stopped
    return trial;
}

double nees(const diddy::navigation::TrajectoryPoint& point) {
    const double ex = point.true_x - point.x;
    const double ey = point.true_y - point.y;
    const double det = point.xx * point.yy - point.xy * point.xy;
    return (point.yy * ex * ex - 2.0 * point.xy * ex * ey + point.xx * ey * ey) / det;
}

}  // namespace

TEST_CASE("filter consistency: the position's NEES over 20 seeded prototype runs is within chi-square bounds",
          "[consistency]") {
    constexpr int kRuns = 20;
    constexpr double kLow = 20.706535 / kRuns;   // chi-square(40), 0.5 %
    constexpr double kHigh = 66.765962 / kRuns;  // 99.5 %
    // Turning in place (the first 2.6 s), speeding up, driving (with the stops to turn again that
    // the unequal motors make), and standing at the destination.
    const std::vector<double> times = {2.0, 5.0, 10.0, 20.0, 30.0, 40.0};
    std::vector<double> sum(times.size() + 1, 0.0);
    for (int run = 0; run < kRuns; ++run) {
        const uint64_t seed = static_cast<uint64_t>(run + 1);
        CAPTURE(seed);
        const TrialResult result = diddy::navigation::run_trial(consistent_trial(seed));
        REQUIRE(result.finished);
        REQUIRE_FALSE(result.trajectory.empty());
        for (std::size_t k = 0; k < times.size(); ++k) {
            CAPTURE(times[k]);
            const auto point = std::find_if(result.trajectory.begin(), result.trajectory.end(),
                                            [&](const auto& p) { return std::abs(p.t_s - times[k]) < 1e-9; });
            REQUIRE(point != result.trajectory.end());  // still on its way
            sum[k] += nees(*point);
        }
        // The end: standing where it stopped.
        CHECK(result.trajectory.back().true_x == result.true_x);
        sum.back() += nees(result.trajectory.back());
    }
    for (std::size_t k = 0; k <= times.size(); ++k) {
        const double mean = sum[k] / kRuns;
        INFO((k < times.size() ? "at t = " + std::to_string(times[k]) + " s" : std::string("at the end")) +
             ": mean NEES " + std::to_string(mean) + " (consistent: " + std::to_string(kLow) + " to " +
             std::to_string(kHigh) + ")");
        CHECK(mean >= kLow);
        CHECK(mean <= kHigh);
    }
}

TEST_CASE("navigation trial: the same seed twice gives bit-identical runs", "[determinism]") {
    for (const char* estimator : {"fused", "dead_reckoning"}) {
        CAPTURE(estimator);
        const auto trial = [&](uint64_t seed) {
            TrialSettings settings;
            settings.simulator = diddy::simulator::settings_from_config(
                config_of("simulator", "sensors = \"xloborg\"\nseed = " + std::to_string(seed) + "\n"));
            settings.pathfinder = diddy::pathfinder::settings_from_config(
                                      config_of("pathfinder", std::string("estimator = \"") + estimator + "\"\n"))
                                      .logic;
            settings.route = {{2.5, 3.5}};
            settings.max_seconds = 120.0;
            return diddy::navigation::run_trial(settings);
        };
        const TrialResult a = trial(7);
        const TrialResult b = trial(7);
        const auto same = [](double x, double y) { return std::bit_cast<uint64_t>(x) == std::bit_cast<uint64_t>(y); };
        CHECK(same(a.estimate_x, b.estimate_x));
        CHECK(same(a.estimate_y, b.estimate_y));
        CHECK(same(a.true_x, b.true_x));
        CHECK(same(a.true_y, b.true_y));
        CHECK(same(a.arrive_s, b.arrive_s));
        CHECK(a.finished == b.finished);
        REQUIRE(a.trajectory.size() == b.trajectory.size());
        REQUIRE(a.trajectory.size() > 100);
        bool identical = true;
        for (std::size_t i = 0; i < a.trajectory.size(); ++i) {
            const auto& p = a.trajectory[i];
            const auto& q = b.trajectory[i];
            identical = identical && same(p.x, q.x) && same(p.y, q.y) && same(p.xx, q.xx) && same(p.xy, q.xy) &&
                        same(p.yy, q.yy) && same(p.true_x, q.true_x) && same(p.true_y, q.true_y);
        }
        CHECK(identical);
        // And the seed matters: another robot, another run.
        const TrialResult c = trial(8);
        CHECK_FALSE(same(a.estimate_x, c.estimate_x));
    }
}
