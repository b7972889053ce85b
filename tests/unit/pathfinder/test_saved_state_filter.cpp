// Saved state version 4: the fused estimator's state and covariance across a reload, and the
// texts of version 3 (before the filter) still read.

#include "pathfinder.hpp"
#include "readings.hpp"

#include <diddy/movement_power.hpp>
#include "saved_state.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace diddy::pathfinder;
using Catch::Matchers::Contains;

namespace {

PathfinderSettings fused_settings() {
    PathfinderSettings settings;
    settings.estimator.kind = EstimatorKind::fused;
    settings.navigation.stop_braking_mps2 = 0.04;
    return settings;
}

// The robot answers each state with its power, as the robot component does.
void answer(Pathfinder& pathfinder, const MeasurementOutcome& outcome, std::vector<PhysicalState>* states = nullptr) {
    for (const ProcessedGroup& processed : outcome.processed) {
        const auto power = diddy::movement_power(static_cast<int8_t>(processed.state.movement_state)).value();
        pathfinder.on_engine_power(processed.state.utime, {double(power.first), double(power.second)}, processed.state.utime);
        if (states) states->push_back(processed.state);
    }
}

// 100 Hz, bearing 30 (towards the destination: FORWARD) and an accelerometer's offset.
void drive(Pathfinder& pathfinder, int64_t from_utime, int steps, std::vector<PhysicalState>* states = nullptr) {
    for (int i = 0; i < steps; ++i) {
        const int64_t utime = from_utime + i * 10'000;
        answer(pathfinder, pathfinder.on_measurement(test::magnetometer(utime, 30.0 + 0.2 * std::sin(i)), utime), states);
        answer(pathfinder, pathfinder.on_measurement(test::accelerometer(utime, 0.13), utime), states);
    }
}

// 8 m away at bearing 30 from the start (1, 1).
constexpr double kGoalX = 1.0 + 8.0 * 0.5;
const double kGoalY = 1.0 + 8.0 * std::sqrt(3.0) / 2.0;

void check_same_filter(const FusedEstimator::Saved& a, const FusedEstimator::Saved& b) {
    for (int i = 0; i < FusedEstimator::kStates; ++i) {
        CAPTURE(i);
        CHECK(test::same_bits(a.state[i], b.state[i]));
        for (int j = 0; j < FusedEstimator::kStates; ++j) {
            CAPTURE(j);
            CHECK(test::same_bits(a.covariance(i, j), b.covariance(i, j)));
        }
    }
    CHECK(a.bearing_known == b.bearing_known);
}

}  // namespace

TEST_CASE("saved state v4: the filter's state and covariance keep every bit", "[saved state]") {
    SavedState state;
    state.estimate = {1.2345678901234567, 3.3333333333333335, 30.963756532073521, 0.07999999999999999, -0.04, std::nullopt};
    FusedEstimator::Saved filter;
    for (int i = 0; i < FusedEstimator::kStates; ++i) {
        filter.state[i] = std::sqrt(2.0) * (i + 1) / 3.0;
        for (int j = 0; j < FusedEstimator::kStates; ++j) {
            filter.covariance(i, j) = (i == j ? 1.0 : -0.1) * std::pow(10.0, -(i + j)) / 7.0;
        }
    }
    filter.covariance(6, 0) = std::numeric_limits<double>::denorm_min();
    filter.covariance(0, 6) = -0.0;
    filter.bearing_known = true;
    state.filter = filter;
    state.late_samples_used = 12;
    state.late_samples_dropped = 3;

    const std::string text = to_json(state);
    CHECK_THAT(text, Contains("\"version\":4"));
    const SavedState back = saved_state_from_json(text);
    REQUIRE(back.filter.has_value());
    check_same_filter(*back.filter, filter);
    CHECK(back.late_samples_used == 12);
    CHECK(back.late_samples_dropped == 3);

    SavedState without_filter;  // dead reckoning's
    const SavedState back_without = saved_state_from_json(to_json(without_filter));
    CHECK_FALSE(back_without.filter.has_value());
}

TEST_CASE("saved state v4: a filter of the wrong size is refused with a reason", "[saved state]") {
    SavedState state;
    state.filter = FusedEstimator::Saved{FusedEstimator::Vector::Zero(), FusedEstimator::Matrix::Identity(), false};
    std::string text = to_json(state);
    // The state's array: kStates zeros; one fewer is refused.
    const int n = FusedEstimator::kStates;
    std::string zeros = "0.0";
    for (int i = 1; i < n - 1; ++i) zeros += ",0.0";
    const std::string all = "\"state\":[" + zeros + ",0.0]";
    REQUIRE(text.find(all) != std::string::npos);
    text.replace(text.find(all), all.size(), "\"state\":[" + zeros + "]");
    CHECK_THROWS_WITH(saved_state_from_json(text),
                      Contains("the filter has " + std::to_string(n - 1) + " states and " + std::to_string(n * n) +
                               " covariances, not " + std::to_string(n) + " and " + std::to_string(n * n)));
}

TEST_CASE("saved state v3: a text from before the filter is still read", "[saved state]") {
    const std::string version_3 = R"({"format": "diddy.pathfinder.state", "version": 3,
        "estimate": {"x": 2.0, "y": 3.0, "bearing_deg": 45.0, "velocity_mps": 0.05, "acceleration_mps2": 0.01},
        "last_group_utime": 1500000, "waiting_groups": [],
        "route": [[2.5, 3.5]],
        "sensors": {"started_utime": 1000000, "bearing": {"newest_utime": 1500000, "sensor": "magnetometer"},
                    "acceleration": {"newest_utime": 1500000, "sensor": "accelerometer"}},
        "rejected_measurements": 2, "movement_state": 1, "quiet_since_utime": null, "whiteboard": null})";
    const SavedState back = saved_state_from_json(version_3);
    CHECK(back.estimate.x == 2.0);
    CHECK(back.estimate.velocity_mps == 0.05);
    CHECK(back.movement_state == MovementState::forward);
    CHECK_FALSE(back.filter.has_value());
    CHECK(back.late_samples_used == 0);
    CHECK(back.late_samples_dropped == 0);

    // A fused pathfinder continues from its estimate, with the covariance of the settings.
    Pathfinder pathfinder(fused_settings());
    CHECK(pathfinder.restore(back).empty());
    const FusedEstimator* fused = pathfinder.estimator().fused();
    REQUIRE(fused != nullptr);
    CHECK(fused->state()[FusedEstimator::px] == 2.0);
    CHECK(fused->state()[FusedEstimator::py] == 3.0);
    CHECK(pathfinder.estimate().bearing_deg == Approx(45.0).epsilon(1e-14));
    CHECK(fused->state()[FusedEstimator::speed] == 0.05);
    CHECK(fused->state()[FusedEstimator::scale] == 1.0);
    const FusedSettings defaults;
    CHECK(fused->covariance()(FusedEstimator::px, FusedEstimator::px) ==
          Approx(defaults.start_position_sd_m * defaults.start_position_sd_m));
    CHECK(pathfinder.estimate().uncertainty->bearing_sd_deg == Approx(defaults.compass_noise_deg));
    CHECK(fused->last_utime() == 1'500'000);
}

TEST_CASE("saved state v4: a reloaded fused pathfinder continues bit for bit", "[saved state]") {
    Pathfinder original(fused_settings());
    REQUIRE(original.on_command({route_action::go_to, kGoalX, kGoalY}).outcome.accepted);
    drive(original, 1'000'000, 300);
    REQUIRE(original.estimate().velocity_mps > 0.01);  // driving when it is reloaded
    // Reload between the two halves of a group.
    original.on_measurement(test::magnetometer(4'000'000, 31.0), 4'000'000);
    const SavedState saved = original.save();
    REQUIRE(saved.filter.has_value());

    Pathfinder reloaded(fused_settings());
    CHECK(reloaded.restore(saved_state_from_json(to_json(saved))).empty());
    REQUIRE(reloaded.estimator().fused() != nullptr);
    check_same_filter(reloaded.estimator().fused()->save(), original.estimator().fused()->save());

    std::vector<PhysicalState> a;
    std::vector<PhysicalState> b;
    for (Pathfinder* pathfinder : {&original, &reloaded}) {
        answer(*pathfinder, pathfinder->on_measurement(test::accelerometer(4'000'000, 0.13), 4'000'000));
    }
    drive(original, 4'010'000, 100, &a);
    drive(reloaded, 4'010'000, 100, &b);
    REQUIRE(a.size() == 100);
    REQUIRE(b.size() == a.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        CAPTURE(i);
        INFO("x " << a[i].estimate.x - b[i].estimate.x << " m, v " << a[i].estimate.velocity_mps - b[i].estimate.velocity_mps
                  << " m/s apart");
        CHECK(test::same_bits(a[i].estimate.x, b[i].estimate.x));
        CHECK(test::same_bits(a[i].estimate.y, b[i].estimate.y));
        CHECK(test::same_bits(a[i].estimate.velocity_mps, b[i].estimate.velocity_mps));
        CHECK(test::same_bits(a[i].estimate.uncertainty->xx_m2, b[i].estimate.uncertainty->xx_m2));
        CHECK(a[i].movement_state == MovementState::forward);
    }
    CHECK(a.back().estimate.velocity_mps > 0.03);
}
