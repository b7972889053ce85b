#include "pathfinder.hpp"
#include "readings.hpp"
#include "saved_state.hpp"

#include <catch2/catch.hpp>

#include <stdexcept>

using namespace diddy::pathfinder;
using Catch::Matchers::Contains;

namespace {

// Feeds 10 Hz readings: bearing 30, accelerating.
void drive(Pathfinder& pathfinder, int64_t from_utime, int steps, std::vector<PhysicalState>* states = nullptr) {
    for (int i = 0; i < steps; ++i) {
        const int64_t utime = from_utime + i * 100'000;
        pathfinder.on_measurement(test::magnetometer(utime, 30.0 + 0.01 * i), utime);
        const MeasurementOutcome outcome = pathfinder.on_measurement(test::accelerometer(utime, 0.01), utime);
        if (states) {
            for (const ProcessedGroup& processed : outcome.processed) states->push_back(processed.state);
        }
    }
}

}  // namespace

TEST_CASE("saved state: JSON round trip keeps every bit", "[saved state]") {
    SavedState state;
    state.estimate = {1.2345678901234567, 3.3333333333333335, 30.963756532073521, 0.07999999999999999, -0.04};
    state.last_group_utime = 1'234'567'890'123'456;
    state.waiting_groups = {Sample{1'234'567'890'223'456, 31.1, std::nullopt},
                            Sample{1'234'567'890'233'456, 31.2, std::nullopt}};
    state.route = {{2.5, 3.5}, {0.1, 9.9}};
    state.sensors = {1'234'567'890'000'000, {1'234'567'890'223'456, "mag_b"}, {std::nullopt, ""}};
    state.rejected_measurements = 17;
    state.whiteboard = WhiteboardCursor{"00c0ffee00c0ffee", 4242};
    state.movement_state = MovementState::rotate_left;
    state.quiet_since_utime = 1'234'567'890'100'000;

    const SavedState back = saved_state_from_json(to_json(state));
    CHECK(test::same_bits(back.estimate.x, state.estimate.x));
    CHECK(test::same_bits(back.estimate.y, state.estimate.y));
    CHECK(test::same_bits(back.estimate.bearing_deg, state.estimate.bearing_deg));
    CHECK(test::same_bits(back.estimate.velocity_mps, state.estimate.velocity_mps));
    CHECK(test::same_bits(back.estimate.acceleration_mps2, state.estimate.acceleration_mps2));
    CHECK(back.last_group_utime == state.last_group_utime);
    REQUIRE(back.waiting_groups.size() == 2);
    CHECK(back.waiting_groups[0].utime == state.waiting_groups[0].utime);
    CHECK(back.waiting_groups[0].bearing_deg == 31.1);
    CHECK_FALSE(back.waiting_groups[0].acceleration_x_mps2.has_value());
    CHECK(back.waiting_groups[1].bearing_deg == 31.2);
    CHECK(back.route == state.route);
    CHECK(back.sensors.started_utime == state.sensors.started_utime);
    CHECK(back.sensors.bearing.newest_utime == state.sensors.bearing.newest_utime);
    CHECK(back.sensors.bearing.sensor == "mag_b");
    CHECK_FALSE(back.sensors.acceleration.newest_utime.has_value());
    CHECK(back.rejected_measurements == 17);
    REQUIRE(back.whiteboard.has_value());
    CHECK(back.whiteboard->whiteboard_id == "00c0ffee00c0ffee");
    CHECK(back.whiteboard->last_read_id == 4242);
    CHECK(back.movement_state == MovementState::rotate_left);
    CHECK(back.quiet_since_utime == state.quiet_since_utime);
}

TEST_CASE("saved state: a version 1 state (before the cursor) still restores", "[saved state]") {
    const std::string version_1 = R"({"format": "diddy.pathfinder.state", "version": 1,
        "estimate": {"x": 2.0, "y": 3.0, "bearing_deg": 45.0, "velocity_mps": 0.05, "acceleration_mps2": 0.0},
        "last_group_utime": 1500000, "pending_group": {"utime": 1510000, "bearing_deg": 44.0, "acceleration_x_mps2": null},
        "route": [[2.5, 3.5]],
        "newest_measurement_utime": 1500000, "rejected_measurements": 2})";
    const SavedState back = saved_state_from_json(version_1);
    CHECK(back.estimate.x == 2.0);
    CHECK(back.route.size() == 1);
    CHECK(back.sensors.bearing.newest_utime == 1'500'000);
    CHECK(back.sensors.acceleration.newest_utime == 1'500'000);
    CHECK_FALSE(back.whiteboard.has_value());
    REQUIRE(back.waiting_groups.size() == 1);
    CHECK(back.waiting_groups.front().bearing_deg == 44.0);
    CHECK(back.movement_state == MovementState::stopped);  // not in version 1: as a fresh pathfinder
    CHECK_FALSE(back.quiet_since_utime.has_value());
}

TEST_CASE("saved state: a fresh pathfinder round-trips too", "[saved state]") {
    Pathfinder pathfinder(PathfinderSettings{});
    const SavedState back = saved_state_from_json(to_json(pathfinder.save()));
    CHECK(back.estimate.x == 1.0);
    CHECK_FALSE(back.last_group_utime.has_value());
    CHECK(back.waiting_groups.empty());
    CHECK(back.route.empty());
}

TEST_CASE("saved state: malformed text is refused with a reason", "[saved state]") {
    CHECK_THROWS_WITH(saved_state_from_json("not json"), Contains("malformed pathfinder state"));
    CHECK_THROWS_WITH(saved_state_from_json("{}"), Contains("not a pathfinder state"));
    CHECK_THROWS_WITH(saved_state_from_json(R"({"format": "diddy.pathfinder.state", "version": 99})"),
                      Contains("version 99"));
    CHECK_THROWS_AS(saved_state_from_json(R"({"format": "diddy.pathfinder.state", "version": 1})"),
                    std::runtime_error);
    SavedState state;
    std::string text = to_json(state);
    const std::string stopped = "\"movement_state\":0";
    REQUIRE(text.find(stopped) != std::string::npos);
    text.replace(text.find(stopped), stopped.size(), "\"movement_state\":7");
    CHECK_THROWS_WITH(saved_state_from_json(text), Contains("movement_state 7 is none of 0 to 5"));
}

TEST_CASE("saved state: a reloaded pathfinder continues bit for bit", "[saved state]") {
    PathfinderSettings settings;
    Pathfinder original(settings);
    REQUIRE(original.on_command({route_action::go_to, 8.0, 9.0}).outcome.accepted);
    REQUIRE(original.on_command({route_action::append, 2.0, 9.0}).outcome.accepted);
    drive(original, 1'000'000, 50);
    // Reload between the two halves of a group.
    original.on_measurement(test::magnetometer(6'000'000, 31.0), 6'000'000);

    Pathfinder reloaded(settings);
    const std::vector<std::string> warnings = reloaded.restore(saved_state_from_json(to_json(original.save())));
    CHECK(warnings.empty());
    CHECK(reloaded.route().waypoints().size() == 2);

    std::vector<PhysicalState> a;
    std::vector<PhysicalState> b;
    original.on_measurement(test::accelerometer(6'000'000, 0.01), 6'000'000);
    reloaded.on_measurement(test::accelerometer(6'000'000, 0.01), 6'000'000);
    drive(original, 6'100'000, 50, &a);
    drive(reloaded, 6'100'000, 50, &b);
    REQUIRE(a.size() == 50);
    REQUIRE(b.size() == a.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        CAPTURE(i);
        CHECK(test::same_bits(a[i].estimate.x, b[i].estimate.x));
        CHECK(test::same_bits(a[i].estimate.y, b[i].estimate.y));
        CHECK(test::same_bits(a[i].estimate.velocity_mps, b[i].estimate.velocity_mps));
        CHECK(a[i].movement_state == b[i].movement_state);
    }
    CHECK(a.back().estimate.x != 1.0);
    // A measurement older than what the old code processed is still refused after the reload.
    CHECK_FALSE(reloaded.on_measurement(test::magnetometer(2'000'000, 0.0), 12'000'000).rejection.empty());
}

TEST_CASE("saved state: waypoints outside a new arena are dropped with a warning", "[saved state]") {
    Pathfinder original(PathfinderSettings{});
    REQUIRE(original.on_command({route_action::go_to, 8.0, 9.0}).outcome.accepted);
    REQUIRE(original.on_command({route_action::append, 2.0, 2.0}).outcome.accepted);

    PathfinderSettings smaller;
    smaller.arena = {0.0, 0.0, 5.0, 5.0};
    Pathfinder reloaded(smaller);
    const std::vector<std::string> warnings = reloaded.restore(original.save());
    REQUIRE(warnings.size() == 1);
    CHECK_THAT(warnings[0], Contains("(8, 9)"));
    REQUIRE(reloaded.route().destination().has_value());
    CHECK(*reloaded.route().destination() == Waypoint{2.0, 2.0});
}
