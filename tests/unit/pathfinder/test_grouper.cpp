#include "measurement_grouper.hpp"
#include "pathfinder.hpp"
#include "readings.hpp"

#include <catch2/catch.hpp>

using namespace diddy::pathfinder;
using Catch::Matchers::Contains;

TEST_CASE("grouping: a group is ready as soon as it has a bearing and an x", "[grouping]") {
    MeasurementGrouper grouper(true);
    GroupingOutcome first = grouper.add(test::bearing_sample(100, 45.0));
    CHECK(first.ready.empty());
    CHECK(first.rejection.empty());
    REQUIRE(grouper.waiting().size() == 1);

    GroupingOutcome second = grouper.add(test::acceleration_sample(100, 0.01));
    REQUIRE(second.ready.size() == 1);
    CHECK(second.ready[0].utime == 100);
    CHECK(second.ready[0].bearing_deg == 45.0);
    CHECK(second.ready[0].acceleration_x_mps2 == 0.01);
    CHECK(grouper.waiting().empty());
    CHECK(grouper.last_ready_utime() == 100);
}

TEST_CASE("grouping: the group is the same whichever half arrives first", "[grouping]") {
    MeasurementGrouper mag_first(true);
    MeasurementGrouper accel_first(true);
    mag_first.add(test::bearing_sample(100, 45.0));
    const GroupingOutcome a = mag_first.add(test::acceleration_sample(100, 0.01));
    accel_first.add(test::acceleration_sample(100, 0.01));
    const GroupingOutcome b = accel_first.add(test::bearing_sample(100, 45.0));
    REQUIRE(a.ready.size() == 1);
    REQUIRE(b.ready.size() == 1);
    CHECK(a.ready[0].bearing_deg == b.ready[0].bearing_deg);
    CHECK(a.ready[0].acceleration_x_mps2 == b.ready[0].acceleration_x_mps2);
}

TEST_CASE("grouping: a group whose sample was lost goes as it is once that sensor has moved on", "[grouping]") {
    MeasurementGrouper grouper(true);
    grouper.add(test::bearing_sample(100, 45.0));  // its accelerometer sample was lost
    CHECK(grouper.add(test::bearing_sample(200, 46.0)).ready.empty());  // the accelerometer may just be late
    const GroupingOutcome outcome = grouper.add(test::acceleration_sample(200, 0.0));  // it was lost
    REQUIRE(outcome.ready.size() == 2);
    CHECK(outcome.ready[0].utime == 100);
    CHECK(outcome.ready[0].bearing_deg == 45.0);
    CHECK_FALSE(outcome.ready[0].acceleration_x_mps2.has_value());
    CHECK(outcome.ready[1].utime == 200);
    CHECK(outcome.ready[1].acceleration_x_mps2 == 0.0);
    CHECK(grouper.waiting().empty());
}

TEST_CASE("grouping: a sensor a step or two behind the other still joins its groups", "[grouping]") {
    // The order a busy machine delivered them in (seen in the whiteboard of a loaded run): the
    // magnetometer's next sample came before the accelerometer's of this instant.
    MeasurementGrouper grouper(true);
    CHECK(grouper.add(test::bearing_sample(100, 45.0)).ready.empty());
    CHECK(grouper.add(test::bearing_sample(200, 46.0)).ready.empty());
    CHECK(grouper.add(test::bearing_sample(300, 47.0)).ready.empty());
    const GroupingOutcome first = grouper.add(test::acceleration_sample(100, 0.01));
    REQUIRE(first.ready.size() == 1);
    CHECK(first.ready[0].utime == 100);
    CHECK(first.ready[0].complete());
    CHECK(first.rejection.empty());
    const GroupingOutcome second = grouper.add(test::acceleration_sample(200, 0.02));
    REQUIRE(second.ready.size() == 1);
    CHECK(second.ready[0].acceleration_x_mps2 == 0.02);
    CHECK(grouper.waiting().size() == 1);
}

TEST_CASE("grouping: a sensor that stopped holds the others back for a few groups only", "[grouping]") {
    MeasurementGrouper grouper(true);
    std::size_t ready = 0;
    for (int64_t utime = 100; utime <= 100 * static_cast<int64_t>(MeasurementGrouper::kMaxWaiting + 5); utime += 100) {
        ready += grouper.add(test::bearing_sample(utime, 45.0)).ready.size();
    }
    CHECK(ready == 5);  // the oldest go as they are, in order
    CHECK(grouper.waiting().size() == MeasurementGrouper::kMaxWaiting);
    CHECK(grouper.last_ready_utime() == 500);
}

TEST_CASE("grouping: a complete newer sample flushes the older group first", "[grouping]") {
    MeasurementGrouper grouper(true);
    grouper.add(test::acceleration_sample(100, 0.01));
    const GroupingOutcome outcome = grouper.add({200, 10.0, 0.02});  // bearing and x in one measurement
    REQUIRE(outcome.ready.size() == 2);
    CHECK(outcome.ready[0].utime == 100);
    CHECK(outcome.ready[1].utime == 200);
    CHECK(grouper.waiting().empty());
}

TEST_CASE("grouping: a measurement older than the last processed group is rejected", "[grouping]") {
    MeasurementGrouper grouper(true);
    grouper.add(test::bearing_sample(200, 45.0));
    grouper.add(test::acceleration_sample(200, 0.01));
    const GroupingOutcome older = grouper.add(test::bearing_sample(150, 45.0));
    CHECK(older.ready.empty());
    CHECK_THAT(older.rejection, Contains("older than the last processed group"));
    // The same utime again: that group is done.
    const GroupingOutcome again = grouper.add(test::acceleration_sample(200, 0.01));
    CHECK(again.ready.empty());
    CHECK_THAT(again.rejection, Contains("already processed"));
}

TEST_CASE("grouping: a late half of a group that went without it is rejected", "[grouping]") {
    MeasurementGrouper grouper(true);
    grouper.add(test::bearing_sample(100, 45.0));
    grouper.add({200, 45.0, 0.0});  // the accelerometer moved on: 100 goes without its x
    const GroupingOutcome late = grouper.add(test::acceleration_sample(100, 0.01));
    CHECK(late.ready.empty());
    CHECK_THAT(late.rejection, Contains("older than the last processed group"));
}

TEST_CASE("grouping: a sample older than the waiting group but newer than the last is processed at once",
          "[grouping]") {
    MeasurementGrouper grouper(true);
    grouper.add({100, 45.0, 0.0});             // processed
    grouper.add(test::bearing_sample(300, 45.0));  // waiting
    const GroupingOutcome outcome = grouper.add(test::acceleration_sample(200, 0.01));
    REQUIRE(outcome.ready.size() == 1);  // its bearing was lost: a newer one waits already
    CHECK(outcome.ready[0].utime == 200);
    REQUIRE(grouper.waiting().size() == 1);
    CHECK(grouper.waiting().front().utime == 300);
}

TEST_CASE("grouping: a second bearing for the same utime is rejected", "[grouping]") {
    MeasurementGrouper grouper(true);
    grouper.add(test::bearing_sample(100, 45.0));
    const GroupingOutcome outcome = grouper.add(test::bearing_sample(100, 50.0));
    CHECK_THAT(outcome.rejection, Contains("already has a bearing"));
    CHECK(grouper.waiting().front().bearing_deg == 45.0);
    grouper.add(test::acceleration_sample(200, 0.0));
    MeasurementGrouper accelerations(true);
    accelerations.add(test::acceleration_sample(100, 0.01));
    CHECK_THAT(accelerations.add(test::acceleration_sample(100, 0.02)).rejection, Contains("already has an x"));
}

TEST_CASE("grouping off: every measurement is processed on arrival", "[grouping]") {
    MeasurementGrouper grouper(false);
    const GroupingOutcome a = grouper.add(test::bearing_sample(100, 45.0));
    REQUIRE(a.ready.size() == 1);
    CHECK_FALSE(a.ready[0].acceleration_x_mps2.has_value());
    const GroupingOutcome b = grouper.add(test::acceleration_sample(100, 0.01));  // same utime is fine
    REQUIRE(b.ready.size() == 1);
    CHECK(b.ready[0].acceleration_x_mps2 == 0.01);
    const GroupingOutcome older = grouper.add(test::bearing_sample(99, 45.0));
    CHECK(older.ready.empty());
    CHECK_THAT(older.rejection, Contains("older"));
}

namespace {

// A drive with turns and speed changes, at 10 Hz; each step gives one magnetometer and one
// accelerometer reading of the same utime.
struct Step {
    int64_t utime;
    double bearing;
    double acceleration;
};

std::vector<Step> drive() {
    std::vector<Step> steps;
    double bearing = 90.0;
    for (int i = 0; i < 400; ++i) {
        double acceleration = 0.0;
        if (i < 80) {
            bearing -= 0.7;  // turning
        } else if (i < 160) {
            acceleration = 0.01;
        } else if (i < 200) {
            acceleration = -0.04;
        } else if (i < 260) {
            bearing += 1.3;
        } else {
            acceleration = 0.01 * ((i % 7) - 3);
        }
        steps.push_back({1'000'000 + i * 100'000, bearing, acceleration});
    }
    return steps;
}

std::vector<PhysicalState> run(bool magnetometer_first, bool group_by_utime) {
    PathfinderSettings settings;
    settings.group_by_utime = group_by_utime;
    Pathfinder pathfinder(settings);
    REQUIRE(pathfinder.on_command({route_action::go_to, 8.0, 8.0}).outcome.accepted);
    std::vector<PhysicalState> states;
    for (const Step& step : drive()) {
        const Reading mag = test::magnetometer(step.utime, step.bearing);
        const Reading accel = test::accelerometer(step.utime, step.acceleration);
        for (const Reading& reading : magnetometer_first ? std::vector{mag, accel} : std::vector{accel, mag}) {
            const MeasurementOutcome outcome = pathfinder.on_measurement(reading, step.utime);
            REQUIRE(outcome.rejection.empty());
            for (const ProcessedGroup& processed : outcome.processed) states.push_back(processed.state);
        }
    }
    return states;
}

bool same(const PhysicalState& a, const PhysicalState& b) {
    return a.utime == b.utime && test::same_bits(a.estimate.x, b.estimate.x) &&
           test::same_bits(a.estimate.y, b.estimate.y) &&
           test::same_bits(a.estimate.bearing_deg, b.estimate.bearing_deg) &&
           test::same_bits(a.estimate.velocity_mps, b.estimate.velocity_mps) &&
           test::same_bits(a.estimate.acceleration_mps2, b.estimate.acceleration_mps2) &&
           a.movement_state == b.movement_state;
}

}  // namespace

TEST_CASE("grouping: mag-then-accel and accel-then-mag give bit-identical estimates", "[grouping]") {
    const std::vector<PhysicalState> mag_first = run(true, true);
    const std::vector<PhysicalState> accel_first = run(false, true);
    REQUIRE(mag_first.size() == 400);  // one state per utime
    REQUIRE(accel_first.size() == mag_first.size());
    for (std::size_t i = 0; i < mag_first.size(); ++i) {
        CAPTURE(i);
        REQUIRE(same(mag_first[i], accel_first[i]));
    }
    // And it did go somewhere, so the comparison means something.
    CHECK(mag_first.back().estimate.velocity_mps > 0.0);
    CHECK(mag_first.back().estimate.x != 1.0);
}

TEST_CASE("grouping off: the arrival order changes the estimate (why grouping is the default)", "[grouping]") {
    const std::vector<PhysicalState> mag_first = run(true, false);
    const std::vector<PhysicalState> accel_first = run(false, false);
    REQUIRE(mag_first.size() == 800);  // one state per measurement
    REQUIRE(accel_first.size() == 800);
    CHECK_FALSE(same(mag_first.back(), accel_first.back()));
}

TEST_CASE("pathfinder: every rejected measurement is counted and nothing is processed", "[grouping]") {
    Pathfinder pathfinder(PathfinderSettings{});
    CHECK(pathfinder.on_measurement({1, "m", 1, {}}, 1).rejection == "no loads");
    CHECK_FALSE(pathfinder.on_measurement({1, "m", 2, {{"speed", 1.0}}}, 1).rejection.empty());
    pathfinder.on_measurement(test::magnetometer(10, 0.0), 10);
    pathfinder.on_measurement(test::accelerometer(10, 0.0), 10);
    const MeasurementOutcome old = pathfinder.on_measurement(test::magnetometer(5, 0.0), 10);
    CHECK_FALSE(old.rejection.empty());
    CHECK(old.processed.empty());
    CHECK(pathfinder.rejected_measurements() == 3);
}

TEST_CASE("pathfinder: a processed group's state carries the group's utime and the destination", "[grouping]") {
    Pathfinder pathfinder(PathfinderSettings{});
    REQUIRE(pathfinder.on_command({route_action::go_to, 2.5, 3.5}).outcome.accepted);
    CHECK(pathfinder.on_measurement(test::accelerometer(7'000'000, 0.0), 9'000'000).processed.empty());
    const MeasurementOutcome outcome = pathfinder.on_measurement(test::magnetometer(7'000'000, 90.0), 9'000'000);
    REQUIRE(outcome.processed.size() == 1);
    const PhysicalState& state = outcome.processed[0].state;
    CHECK(state.utime == 7'000'000);  // causal: the samples' time, not the clock's
    CHECK(state.movement_state == MovementState::rotate_left);
    REQUIRE(state.destination.has_value());
    CHECK(*state.destination == Waypoint{2.5, 3.5});
    CHECK(state.estimate.x == 1.0);
    CHECK(state.estimate.y == 1.0);
}

TEST_CASE("pathfinder: CANCEL makes a moving robot brake then stop", "[grouping]") {
    Pathfinder pathfinder(PathfinderSettings{});
    REQUIRE(pathfinder.on_command({route_action::go_to, 1.0, 9.0}).outcome.accepted);
    int64_t utime = 0;
    auto step = [&](double bearing, double acceleration) {
        utime += 100'000;
        pathfinder.on_measurement(test::magnetometer(utime, bearing), utime);
        return pathfinder.on_measurement(test::accelerometer(utime, acceleration), utime).processed.at(0).state;
    };
    CHECK(step(0.0, 0.01).movement_state == MovementState::forward);
    for (int i = 0; i < 50; ++i) step(0.0, 0.01);
    REQUIRE(pathfinder.on_command({route_action::cancel, 0, 0}).outcome.accepted);
    const PhysicalState braking = step(0.0, -0.04);
    CHECK(braking.movement_state == MovementState::breaking);
    CHECK_FALSE(braking.destination.has_value());
    PhysicalState state = braking;
    for (int i = 0; i < 30 && state.movement_state == MovementState::breaking; ++i) state = step(0.0, -0.04);
    CHECK(state.movement_state == MovementState::stopped);
    CHECK(state.estimate.velocity_mps == 0.0);
}
