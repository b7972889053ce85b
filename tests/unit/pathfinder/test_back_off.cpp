// The safety layer's back-off (back_off.hpp): how much ground behind the robot it knows, when
// it starts, when it ends; and in a pathfinder with a map, a robot that stopped short of an
// echo too near to turn reverses, stops, and plans again from where it stands.
#include "back_off.hpp"
#include "pathfinder.hpp"
#include "readings.hpp"

#include "map_file.hpp"  // diddy::map's

#include <catch2/catch.hpp>

#include <cmath>

using namespace diddy::pathfinder;
using Catch::Matchers::Contains;
using test::estimate_at;

namespace {

const Waypoint kGoal{5.0, 1.0, 1, false};
const Echo kNear{"range_front", 0.05, 0.12};

// A BackOff that has seen the robot drive `metres` east from (1, 1) facing east.
BackOff driven_east(double metres, BackOffSettings settings = {}) {
    BackOff back_off(settings);
    back_off.track(MovementState::stopped, estimate_at(1.0, 1.0, 90.0));
    back_off.track(MovementState::forward, estimate_at(1.0 + metres, 1.0, 90.0));
    return back_off;
}

}  // namespace

TEST_CASE("back-off: no need while the echo ahead is clear_ahead_m away or more") {
    BackOff back_off = driven_east(0.5);
    const BackOffStep step = back_off.begin({"range_front", 0.25, 0.12}, estimate_at(1.5, 1.0, 90.0), kGoal, 0);
    CHECK_FALSE(step.reversing);
    CHECK(step.message.empty());
    CHECK_FALSE(back_off.active());
}

TEST_CASE("back-off: reverses at most back_off_m, and only over ground it drove forward on") {
    BackOff far = driven_east(0.5);
    BackOffStep step = far.begin(kNear, estimate_at(1.5, 1.0, 90.0), kGoal, 0);
    CHECK(step.reversing);
    CHECK(step.message == "backing off: range_front reads 0.05 m ahead, nearer than back_off_clear_m 0.25; reversing "
                          "at most 0.1 m (try 1 of 3)");
    CHECK(far.active());

    BackOff near = driven_east(0.04);
    step = near.begin(kNear, estimate_at(1.04, 1.0, 90.0), kGoal, 0);
    CHECK(step.reversing);
    CHECK_THAT(step.message, Contains("reversing at most 0.04 m"));
}

TEST_CASE("back-off: a robot that has just turned in place knows no ground behind it and stays stopped") {
    BackOff back_off = driven_east(0.5);
    back_off.track(MovementState::rotate_left, estimate_at(1.5, 1.0, 60.0));
    const BackOffStep step = back_off.begin(kNear, estimate_at(1.5, 1.0, 60.0), kGoal, 0);
    CHECK_FALSE(step.reversing);
    CHECK_THAT(step.message, Contains("cannot back off: it has not driven forward since it started or last turned") && Contains("clear the way"));
}

TEST_CASE("back-off: reversing uses up the ground behind") {
    BackOff back_off = driven_east(0.5);
    back_off.track(MovementState::reverse, estimate_at(1.45, 1.0, 90.0, -0.05));
    back_off.track(MovementState::forward, estimate_at(1.47, 1.0, 90.0));
    // 0.5 - 0.05 + 0.02 = 0.47 m known: more than back_off_m, so still 0.1 m.
    CHECK_THAT(back_off.begin(kNear, estimate_at(1.47, 1.0, 90.0), kGoal, 0).message, Contains("at most 0.1 m"));
    BackOff short_one = driven_east(0.06);
    short_one.track(MovementState::reverse, estimate_at(1.02, 1.0, 90.0, -0.05));
    CHECK_THAT(short_one.begin(kNear, estimate_at(1.02, 1.0, 90.0), kGoal, 0).message, Contains("at most 0.02 m"));
}

TEST_CASE("back-off: ends where the robot, braking, stops at the limit") {
    BackOffSettings settings;
    settings.braking_mps2 = 0.04;
    BackOff back_off = driven_east(0.5, settings);
    REQUIRE(back_off.begin(kNear, estimate_at(1.5, 1.0, 90.0), kGoal, 0).reversing);
    // 0.05 m back at 0.05 m/s: braking takes 0.031 m more, 0.081 m in all: on.
    CHECK(back_off.step(estimate_at(1.45, 1.0, 90.0, -0.05), kNear, std::nullopt, 0).reversing);
    // 0.07 m back: 0.101 m with the braking: done.
    const BackOffStep done = back_off.step(estimate_at(1.43, 1.0, 90.0, -0.05), kNear, std::nullopt, 0);
    CHECK_FALSE(done.reversing);
    CHECK(done.message == "backed off 0.07 m, as far as it may (0.1 m): planning again from (1.43, 1)");
    CHECK_FALSE(back_off.active());
}

TEST_CASE("back-off: ends when the echo ahead is clear, or gone, or a sensor behind sees something") {
    BackOff clear = driven_east(0.5);
    REQUIRE(clear.begin(kNear, estimate_at(1.5, 1.0, 90.0), kGoal, 0).reversing);
    CHECK_THAT(clear.step(estimate_at(1.48, 1.0, 90.0, -0.01), Echo{"range_front", 0.26, 0.12}, std::nullopt, 0).message,
               Contains("clear ahead"));

    BackOff gone = driven_east(0.5);
    REQUIRE(gone.begin(kNear, estimate_at(1.5, 1.0, 90.0), kGoal, 0).reversing);
    CHECK_FALSE(gone.step(estimate_at(1.48, 1.0, 90.0, -0.01), std::nullopt, std::nullopt, 0).reversing);

    BackOff rear = driven_east(0.5);
    REQUIRE(rear.begin(kNear, estimate_at(1.5, 1.0, 90.0), kGoal, 0).reversing);
    const BackOffStep stopped =
        rear.step(estimate_at(1.49, 1.0, 90.0, -0.01), kNear, std::string("range_rear reads 0.1 m behind (safety_stop_m 0.15)"), 0);
    CHECK_FALSE(stopped.reversing);
    CHECK_THAT(stopped.message, Contains("backed off 0.01 m, range_rear reads 0.1 m behind"));
}

TEST_CASE("back-off: one that goes on for longest_us ends anyway: a robot held from behind would reverse for ever") {
    BackOff back_off = driven_east(0.5);
    REQUIRE(back_off.begin(kNear, estimate_at(1.5, 1.0, 90.0), kGoal, 1'000'000).reversing);
    CHECK(back_off.step(estimate_at(1.5, 1.0, 90.0), kNear, std::nullopt, 10'999'999).reversing);
    const BackOffStep done = back_off.step(estimate_at(1.5, 1.0, 90.0), kNear, std::nullopt, 11'000'000);
    CHECK_FALSE(done.reversing);
    CHECK(done.message == "backed off 0 m, given up after 10 s (is something holding it, or is the estimate not "
                          "moving?): planning again from (1.5, 1)");
}

TEST_CASE("back-off: after back_off_tries towards one destination the robot stays stopped; a new one starts afresh") {
    BackOffSettings settings;
    settings.tries = 2;
    BackOff back_off = driven_east(0.5, settings);
    for (int i = 0; i < 2; ++i) {
        REQUIRE(back_off.begin(kNear, estimate_at(1.5, 1.0, 90.0), kGoal, 0).reversing);
        back_off.step(estimate_at(1.5, 1.0, 90.0), std::nullopt, std::nullopt, 0);  // clear: done
        back_off.track(MovementState::forward, estimate_at(1.5, 1.0, 90.0));
    }
    CHECK(back_off.exhausted(kGoal));
    const BackOffStep refused = back_off.begin(kNear, estimate_at(1.5, 1.0, 90.0), kGoal, 0);
    CHECK_FALSE(refused.reversing);
    CHECK(refused.message == "backed off 2 times on the way to (5, 1) and stopped short again (back_off_tries 2): "
                             "stays stopped; clear the way or send another goal");
    CHECK(back_off.begin(kNear, estimate_at(1.5, 1.0, 90.0), Waypoint{5.0, 3.0, 2, false}, 0).reversing);
    CHECK(back_off.backed_off() == 3);
}

TEST_CASE("back-off: 0 back_off_m never backs off") {
    BackOffSettings settings;
    settings.back_off_m = 0.0;
    BackOff back_off = driven_east(0.5, settings);
    const BackOffStep step = back_off.begin(kNear, estimate_at(1.5, 1.0, 90.0), kGoal, 0);
    CHECK_FALSE(step.reversing);
    CHECK(step.message.empty());
}

namespace {

// The range component's reading of the front sensor, 0.12 m ahead of the centre.
Reading front(int64_t utime, double range_m) {
    return {utime, "range_front", 0, {{"range", range_m}, {"echo", 1.0}, {"mount_x", 0.12}, {"mount_y", 0.0},
                                      {"mount_yaw", 0.0}, {"cone", 15.0}}};
}

struct Drive {
    Pathfinder pathfinder;
    int64_t utime = 1'000'000;

    // One 10 ms group facing east with the accelerometer's x.
    ProcessedGroup step(double acceleration_mps2) {
        utime += 10'000;
        pathfinder.on_measurement(test::accelerometer(utime, acceleration_mps2), utime);
        auto processed = pathfinder.on_measurement(test::magnetometer(utime, 90.0), utime).processed;
        REQUIRE(processed.size() == 1);
        return processed[0];
    }
};

PathfinderSettings on_arena() {
    PathfinderSettings settings;  // dead reckoning: the accelerometer alone moves the estimate
    settings.planning.map_file = std::string(MAPS_DIR) + "/arena.yaml";
    settings.planning.map = std::make_shared<const diddy::map::OccupancyGrid>(diddy::map::load_map(settings.planning.map_file));
    return settings;
}

}  // namespace

TEST_CASE("back-off: a pathfinder stopped short reverses, stops, and plans again from where it stands") {
    Drive drive{Pathfinder(on_arena())};
    drive.step(0.0);
    REQUIRE(drive.pathfinder.on_command({route_action::go_to, 5.0, 1.0, 1}).outcome.accepted);
    // East at 0.1 m/s for 1 s: 0.1 m of ground behind it.
    CHECK(drive.step(1.0).decision.movement_state == MovementState::forward);
    for (int i = 0; i < 9; ++i) drive.step(1.0);
    for (int i = 0; i < 100; ++i) REQUIRE(drive.step(0.0).decision.movement_state == MovementState::forward);
    const double stopped_short_at = drive.pathfinder.estimate().x;
    // Something 0.05 m ahead of the sensor: it brakes, and standing, backs off.
    drive.pathfinder.on_measurement(front(drive.utime + 5'000, 0.05), drive.utime + 5'000);
    ProcessedGroup processed = drive.step(0.0);
    CHECK(processed.decision.movement_state == MovementState::breaking);
    CHECK_THAT(processed.safety_stop, Contains("stopped short: range_front reads 0.05 m ahead"));
    int braking = 0;
    while (processed.decision.movement_state == MovementState::breaking && braking++ < 100) {
        drive.pathfinder.on_measurement(front(drive.utime + 5'000, 0.05), drive.utime + 5'000);
        processed = drive.step(drive.pathfinder.estimate().velocity_mps > 0.0 ? -1.0 : 0.0);
    }
    REQUIRE(processed.decision.movement_state == MovementState::reverse);
    CHECK_THAT(processed.safety_stop, Contains("backing off: range_front reads 0.05 m ahead") && Contains("at most 0.1 m"));
    // Backwards at up to 0.05 m/s (the echo stays where it is), until it would stop 0.1 m back.
    int reversing = 0;
    while (processed.decision.movement_state == MovementState::reverse && reversing++ < 1000) {
        drive.pathfinder.on_measurement(front(drive.utime + 5'000, 0.05), drive.utime + 5'000);
        processed = drive.step(drive.pathfinder.estimate().velocity_mps > -0.05 ? -1.0 : 0.0);
        CHECK(drive.pathfinder.estimate().velocity_mps <= 0.0);
    }
    CHECK(processed.decision.movement_state == MovementState::breaking);
    CHECK_THAT(processed.backed_off, Contains("backed off 0.0") && Contains("as far as it may (0.1 m)"));
    CHECK(drive.pathfinder.estimate().x < stopped_short_at);
    REQUIRE(processed.route_change);
    CHECK_FALSE(processed.route_change->blocked);
    CHECK_THAT(processed.route_change->message,
               Contains("too near the robot to plan from; backed off to (") && Contains("planned again"));
    CHECK(drive.pathfinder.route().waypoints().back() == Waypoint{5.0, 1.0, 1, false});
}

TEST_CASE("back-off: without a map the robot only stops short") {
    Drive drive{Pathfinder(PathfinderSettings{})};
    drive.step(0.0);
    REQUIRE(drive.pathfinder.on_command({route_action::go_to, 5.0, 1.0, 1}).outcome.accepted);
    for (int i = 0; i < 10; ++i) drive.step(1.0);
    for (int i = 0; i < 20; ++i) drive.step(-0.5);  // and stops again
    REQUIRE(std::abs(drive.pathfinder.estimate().velocity_mps) < 1e-9);
    drive.pathfinder.on_measurement(front(drive.utime + 5'000, 0.05), drive.utime + 5'000);
    const ProcessedGroup processed = drive.step(0.0);
    CHECK(processed.decision.movement_state == MovementState::stopped);
    CHECK(processed.safety_stop == "stopped short: range_front reads 0.05 m ahead (safety_stop_m 0.15)");
}

TEST_CASE("back-off: a turn in place whose corners would reach an echo ahead backs off first (with a map)") {
    Drive drive{Pathfinder(on_arena())};
    drive.step(0.0);
    // East 0.1 m, then stops.
    REQUIRE(drive.pathfinder.on_command({route_action::go_to, 5.0, 1.0, 1}).outcome.accepted);
    for (int i = 0; i < 10; ++i) drive.step(1.0);
    for (int i = 0; i < 100; ++i) drive.step(0.0);
    for (int i = 0; i < 10; ++i) drive.step(-1.0);
    REQUIRE(std::abs(drive.pathfinder.estimate().velocity_mps) < 1e-9);
    // A goal north: the robot would turn left, with something 0.02 m before the sensor (0.14 m
    // from the centre, the corners reach 0.156 m).
    REQUIRE(drive.pathfinder.on_command({route_action::go_to, 1.1, 3.0, 2}).outcome.accepted);
    drive.pathfinder.on_measurement(front(drive.utime + 5'000, 0.02), drive.utime + 5'000);
    const ProcessedGroup processed = drive.step(0.0);
    CHECK(processed.decision.movement_state == MovementState::reverse);
    CHECK_THAT(processed.safety_stop, Contains("backing off: range_front reads 0.02 m ahead"));
    // Further off (0.22 m from the centre, beyond the lethal radius), it turns.
    Drive clear{Pathfinder(on_arena())};
    clear.step(0.0);
    REQUIRE(clear.pathfinder.on_command({route_action::go_to, 1.0, 3.0, 2}).outcome.accepted);
    clear.pathfinder.on_measurement(front(clear.utime + 5'000, 0.10), clear.utime + 5'000);
    CHECK(clear.step(0.0).decision.movement_state == MovementState::rotate_left);
}

TEST_CASE("back-off: a robot standing too near what it saw to plan from, with no ground behind, plans its way out") {
    Drive drive{Pathfinder(on_arena())};
    drive.step(0.0);
    REQUIRE(drive.pathfinder.on_command({route_action::go_to, 1.0, 3.0, 2}).outcome.accepted);
    // 0.17 m from the centre: within the lethal radius; it has not moved, so it cannot back off.
    drive.pathfinder.on_measurement(front(drive.utime + 5'000, 0.05), drive.utime + 5'000);
    const ProcessedGroup processed = drive.step(0.0);
    CHECK_THAT(processed.safety_stop, Contains("too near the robot to plan from; cannot back off: it has not driven forward"));
    REQUIRE(processed.route_change);
    CHECK_FALSE(processed.route_change->blocked);
    CHECK_THAT(processed.route_change->message, Contains("too near the robot to plan from: planned again"));
    // First out of the lethal band, away from what it saw (west of it), at most 0.10 m off.
    const Waypoint out = drive.pathfinder.route().waypoints().front();
    CHECK(out.via);
    CHECK(out.x < 1.0);
    CHECK(std::hypot(out.x - 1.0, out.y - 1.0) <= RoutePlanner::kWayOutM);
    CHECK_FALSE(drive.pathfinder.planner()->costmap().lethal_at({out.x, out.y}));
    CHECK(drive.pathfinder.route().waypoints().back() == Waypoint{1.0, 3.0, 2, false});
}

TEST_CASE("back-off: the safety layer names what stops a turn") {
    SafetyStop safety{SafetySettings{}};
    RangeMeasurement near;
    near.range_m = 0.02;
    near.echo = true;
    near.mount_x_m = 0.12;
    safety.observe("range_front", 1'000'000, near);
    CHECK(safety.why_stop_turning(1'000'000, 0.156) ==
          std::optional<std::string>("range_front reads 0.02 m ahead, too near to turn in place (0.14 m from the "
                                     "centre; its corners reach 0.156 m)"));
    CHECK_FALSE(safety.why_stop_turning(1'000'000, 0.13));
    // A sensor looking behind stops a reversing robot, not a turning one.
    RangeMeasurement behind = near;
    behind.mount_x_m = -0.12;
    behind.mount_yaw_deg = 180.0;
    behind.range_m = 0.10;
    safety.observe("range_rear", 1'000'000, behind);
    CHECK(safety.why_stop_reversing(1'000'000) ==
          std::optional<std::string>("range_rear reads 0.1 m behind (safety_stop_m 0.15)"));
    CHECK_FALSE(safety.why_stop_reversing(1'700'000));  // no longer fresh
}
