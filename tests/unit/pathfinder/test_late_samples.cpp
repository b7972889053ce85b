// Late samples through the Pathfinder: one that arrives after a newer group was processed goes
// into its group (or a group of its own) and the estimator filters again from there, so the
// result is the one of the same samples in order; one later than max_lateness_us is refused.

#include "pathfinder.hpp"
#include "readings.hpp"

#include <catch2/catch.hpp>

#include <diddy/movement_power.hpp>

#include <algorithm>
#include <numbers>
#include <cmath>
#include <random>

using namespace diddy::pathfinder;
using Catch::Matchers::Contains;

namespace {

constexpr int64_t t0 = 1'000'000;
constexpr int64_t step = 10'000;
constexpr int kGroups = 80;

int64_t at(int group) { return t0 + group * step; }

// 100 Hz: a compass at 30 degrees with a wobble (the destination's bearing, so that every
// decision is FORWARD) and an accelerometer with an offset and a wobble; group 10's x is a jolt,
// so that leaving it out changes the estimate.
std::vector<Reading> in_order() {
    std::vector<Reading> readings;
    for (int i = 0; i < kGroups; ++i) {
        readings.push_back(test::magnetometer(at(i), 30.0 + 0.3 * std::sin(0.7 * i)));
        readings.push_back(test::accelerometer(at(i), i == 10 ? 0.5 : 0.12 + 0.01 * std::sin(i)));
    }
    return readings;
}

bool is_bearing(const Reading& reading) { return reading.sensor == "magnetometer"; }

std::size_t index_of(const std::vector<Reading>& readings, int64_t utime, bool bearing) {
    const auto found = std::find_if(readings.begin(), readings.end(), [&](const Reading& reading) {
        return reading.utime == utime && is_bearing(reading) == bearing;
    });
    REQUIRE(found != readings.end());
    return static_cast<std::size_t>(found - readings.begin());
}

// The reading of `utime` (a bearing or an x) moved to just after the last reading of `after`.
std::vector<Reading> delayed(std::vector<Reading> readings, int64_t utime, bool bearing, int64_t after) {
    const std::size_t from = index_of(readings, utime, bearing);
    const Reading late = readings[from];
    readings.erase(readings.begin() + static_cast<std::ptrdiff_t>(from));
    const auto last = std::find_if(readings.rbegin(), readings.rend(), [&](const Reading& r) { return r.utime == after; });
    readings.insert(last.base(), late);
    return readings;
}

std::vector<Reading> without(std::vector<Reading> readings, int64_t utime, bool bearing) {
    readings.erase(readings.begin() + static_cast<std::ptrdiff_t>(index_of(readings, utime, bearing)));
    return readings;
}

PathfinderSettings settings_for(EstimatorKind kind, int64_t max_lateness_us = 250'000) {
    PathfinderSettings settings;
    settings.estimator.kind = kind;
    settings.max_lateness_us = max_lateness_us;
    return settings;
}

struct Run {
    Pathfinder pathfinder;
    std::vector<MeasurementOutcome> outcomes;  // one per reading
    std::size_t decisions = 0;
    bool all_forward = true;
};

// Towards a waypoint 8 m away at bearing 30 from the start, the robot answering every state with
// its power (as the robot component does).
Run run(const PathfinderSettings& settings, const std::vector<Reading>& readings) {
    Run result{Pathfinder(settings), {}};
    const double b = 30.0 * std::numbers::pi / 180.0;
    REQUIRE(result.pathfinder.on_command({route_action::go_to, 1.0 + 8.0 * std::sin(b), 1.0 + 8.0 * std::cos(b), 1})
                .outcome.accepted);
    int64_t clock = 0;
    for (const Reading& reading : readings) {
        clock = std::max(clock, reading.utime);
        result.outcomes.push_back(result.pathfinder.on_measurement(reading, clock));
        for (const ProcessedGroup& group : result.outcomes.back().processed) {
            ++result.decisions;
            result.all_forward = result.all_forward && group.state.movement_state == MovementState::forward;
            const auto power = diddy::movement_power(static_cast<int8_t>(group.state.movement_state)).value();
            result.pathfinder.on_engine_power(group.state.utime, {double(power.first), double(power.second)}, group.state.utime);
        }
    }
    return result;
}

void check_same_estimate(const Run& late, const Run& reference) {
    // The same decisions (so the same powers) in both.
    CHECK(late.all_forward);
    CHECK(reference.all_forward);
    CHECK(late.decisions > 0);
    const Pathfinder& a = late.pathfinder;
    const Pathfinder& b = reference.pathfinder;
    const Estimate& x = a.estimate();
    const Estimate& y = b.estimate();
    CHECK(test::same_bits(x.x, y.x));
    CHECK(test::same_bits(x.y, y.y));
    CHECK(test::same_bits(x.bearing_deg, y.bearing_deg));
    CHECK(test::same_bits(x.velocity_mps, y.velocity_mps));
    CHECK(test::same_bits(x.acceleration_mps2, y.acceleration_mps2));
    REQUIRE(x.uncertainty.has_value() == y.uncertainty.has_value());
    if (const FusedEstimator* fused = a.estimator().fused()) {
        const FusedEstimator* other = b.estimator().fused();
        REQUIRE(other != nullptr);
        for (int i = 0; i < FusedEstimator::kStates; ++i) {
            CAPTURE(i);
            CHECK(test::same_bits(fused->state()[i], other->state()[i]));
            for (int j = 0; j < FusedEstimator::kStates; ++j) {
                CAPTURE(j);
                CHECK(test::same_bits(fused->covariance()(i, j), other->covariance()(i, j)));
            }
        }
    }
}

bool same_position(const Pathfinder& a, const Pathfinder& b) {
    return test::same_bits(a.estimate().x, b.estimate().x) && test::same_bits(a.estimate().y, b.estimate().y) &&
           test::same_bits(a.estimate().velocity_mps, b.estimate().velocity_mps);
}

EstimatorKind kind_of(int index) { return index == 0 ? EstimatorKind::fused : EstimatorKind::dead_reckoning; }

}  // namespace

TEST_CASE("late samples: a late x goes into its group and the estimate is the in-order one", "[late samples]") {
    const EstimatorKind kind = kind_of(GENERATE(0, 1));
    CAPTURE(estimator_name(kind));
    const PathfinderSettings settings = settings_for(kind);
    const Run reference = run(settings, in_order());
    REQUIRE(reference.pathfinder.late_samples_used() == 0);

    // Group 10's x arrives after group 12: group 10 went on without it when group 11's x came.
    const std::vector<Reading> readings = delayed(in_order(), at(10), false, at(12));
    const Run late = run(settings, readings);
    const MeasurementOutcome& outcome = late.outcomes[index_of(readings, at(10), false)];
    CHECK(outcome.late_used);
    CHECK(outcome.rejection.empty());
    CHECK(outcome.processed.empty());
    CHECK(late.pathfinder.late_samples_used() == 1);
    CHECK(late.pathfinder.late_samples_dropped() == 0);
    CHECK(late.pathfinder.rejected_measurements() == 0);
    check_same_estimate(late, reference);

    // The test can tell: without that x the estimate is another.
    const Run lost = run(settings, without(in_order(), at(10), false));
    CHECK_FALSE(same_position(lost.pathfinder, reference.pathfinder));
}

TEST_CASE("late samples: a late bearing, and one of a utime of its own, too", "[late samples]") {
    const EstimatorKind kind = kind_of(GENERATE(0, 1));
    CAPTURE(estimator_name(kind));
    const PathfinderSettings settings = settings_for(kind);
    SECTION("group 20's bearing after group 22") {
        const Run late = run(settings, delayed(in_order(), at(20), true, at(22)));
        CHECK(late.pathfinder.late_samples_used() == 1);
        check_same_estimate(late, run(settings, in_order()));
    }
    SECTION("a bearing between groups 15 and 16, after group 17") {
        std::vector<Reading> readings = in_order();
        const Reading odd = test::magnetometer(at(15) + 5'000, 31.0);
        readings.insert(readings.begin() + static_cast<std::ptrdiff_t>(index_of(readings, at(15), false)) + 1, odd);
        const Run reference = run(settings, readings);
        const Run late = run(settings, delayed(readings, odd.utime, true, at(17)));
        CHECK(late.pathfinder.late_samples_used() == 1);
        check_same_estimate(late, reference);
        CHECK_FALSE(same_position(reference.pathfinder, run(settings, in_order()).pathfinder));
    }
}

TEST_CASE("late samples: many late samples in random order give the in-order estimate", "[late samples]") {
    const EstimatorKind kind = kind_of(GENERATE(0, 1));
    CAPTURE(estimator_name(kind));
    const PathfinderSettings settings = settings_for(kind);
    // Every fifth sample of the first 50 groups comes 2 to 20 groups late (within 250 ms).
    std::vector<Reading> readings = in_order();
    std::mt19937_64 random(3);
    std::uniform_int_distribution<int> lateness(2, 20);
    int moved = 0;
    for (int i = 0; i < 50; ++i) {
        if (i % 5 != 2) continue;
        const bool bearing = (i / 5) % 2 == 0;
        readings = delayed(readings, at(i), bearing, at(i + lateness(random)));
        ++moved;
    }
    const Run late = run(settings, readings);
    CHECK(late.pathfinder.late_samples_used() == moved);
    CHECK(late.pathfinder.late_samples_dropped() == 0);
    CHECK(late.pathfinder.rejected_measurements() == 0);
    check_same_estimate(late, run(settings, in_order()));
}

TEST_CASE("late samples: exactly max_lateness_us late is used, later is refused and counted", "[late samples]") {
    const EstimatorKind kind = kind_of(GENERATE(0, 1));
    CAPTURE(estimator_name(kind));
    const PathfinderSettings settings = settings_for(kind);
    const Run reference = run(settings, in_order());
    const Run lost = run(settings, without(in_order(), at(10), false));

    SECTION("250 ms: after group 35") {
        const Run late = run(settings, delayed(in_order(), at(10), false, at(35)));
        CHECK(late.pathfinder.late_samples_used() == 1);
        check_same_estimate(late, reference);
    }
    SECTION("260 ms: after group 36") {
        const std::vector<Reading> readings = delayed(in_order(), at(10), false, at(36));
        const Run late = run(settings, readings);
        const MeasurementOutcome& outcome = late.outcomes[index_of(readings, at(10), false)];
        CHECK_FALSE(outcome.late_used);
        CHECK_THAT(outcome.rejection, Contains("max_lateness_ms = 250"));
        CHECK_THAT(outcome.rejection, Contains("260 ms"));
        CHECK(late.pathfinder.late_samples_used() == 0);
        CHECK(late.pathfinder.late_samples_dropped() == 1);
        CHECK(late.pathfinder.rejected_measurements() == 1);
        check_same_estimate(late, lost);  // as if it had never come
    }
}

TEST_CASE("late samples: max_lateness_us = 0 refuses every late one, as the thesis did", "[late samples]") {
    const EstimatorKind kind = kind_of(GENERATE(0, 1));
    CAPTURE(estimator_name(kind));
    const PathfinderSettings settings = settings_for(kind, 0);
    const std::vector<Reading> readings = delayed(in_order(), at(10), false, at(11));  // 10 ms late
    const Run late = run(settings, readings);
    const MeasurementOutcome& outcome = late.outcomes[index_of(readings, at(10), false)];
    CHECK_THAT(outcome.rejection, Contains("max_lateness_ms = 0"));
    CHECK(late.pathfinder.late_samples_used() == 0);
    CHECK(late.pathfinder.late_samples_dropped() == 1);
    check_same_estimate(late, run(settings, without(in_order(), at(10), false)));
}

TEST_CASE("late samples: a second bearing for a processed group is refused but not as too late", "[late samples]") {
    Pathfinder pathfinder(settings_for(EstimatorKind::fused));
    for (int i = 0; i < 5; ++i) {
        pathfinder.on_measurement(test::magnetometer(at(i), 30.0), at(i));
        pathfinder.on_measurement(test::accelerometer(at(i), 0.1), at(i));
    }
    const MeasurementOutcome outcome = pathfinder.on_measurement(test::magnetometer(at(2), 31.0), at(4));
    CHECK_THAT(outcome.rejection, Contains("already has a bearing"));
    CHECK_FALSE(outcome.late_used);
    CHECK(pathfinder.late_samples_used() == 0);
    CHECK(pathfinder.late_samples_dropped() == 0);
    CHECK(pathfinder.rejected_measurements() == 1);
}
