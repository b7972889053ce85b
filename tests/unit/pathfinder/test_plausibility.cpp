// What a stranger's message on the bus cannot do to the pathfinder: measurements stamped in
// the future are refused (and do not make the real ones look old), and a resent command is
// answered again without being done twice.

#include "pathfinder.hpp"
#include "readings.hpp"

#include <catch2/catch.hpp>

using namespace diddy::pathfinder;

TEST_CASE("plausibility: samples stamped in the future are refused and the real ones still count", "[plausibility]") {
    Pathfinder pathfinder(PathfinderSettings{});
    const int64_t now = 5'000'000;
    CHECK_THAT(pathfinder.on_measurement(test::magnetometer(now + 1'000'001, 10.0), now).implausible,
               Catch::Contains("ms ahead of the clock (max_ahead_ms = 1000)"));
    const MeasurementOutcome forged = pathfinder.on_measurement(test::magnetometer(INT64_MAX, 10.0), now);
    CHECK_THAT(forged.implausible, Catch::Contains("beyond any clock"));
    CHECK(forged.processed.empty());
    // Beyond any clock is refused even before the clock's first tick.
    CHECK_THAT(pathfinder.on_measurement(test::magnetometer(INT64_MAX, 10.0), 0).implausible,
               Catch::Contains("beyond any clock"));
    CHECK(pathfinder.rejected_measurements() == 0);  // refused as impossible, not as unusable
    pathfinder.on_measurement(test::magnetometer(now, 45.0), now);
    const MeasurementOutcome real = pathfinder.on_measurement(test::accelerometer(now, 0.0), now);
    CHECK(real.rejection.empty());
    REQUIRE(real.processed.size() == 1);
    CHECK(real.processed.front().state.estimate.bearing_deg == 45.0);
    CHECK(pathfinder.on_measurement(test::magnetometer(now + 999'000, 45.0), now).implausible.empty());  // within
}

TEST_CASE("plausibility: a sample stamped far behind the clock is refused too, even INT64_MIN", "[plausibility]") {
    // Dead reckoning from a group at INT64_MIN to the next real one would integrate over
    // 292,000 years.
    Pathfinder pathfinder(PathfinderSettings{});
    const int64_t now = 50'000'000;
    CHECK_THAT(pathfinder.on_measurement(test::magnetometer(now - 10'000'001, 10.0), now).implausible,
               Catch::Contains("ms behind the clock (max_behind_ms = 10000)"));
    CHECK_THAT(pathfinder.on_measurement(test::magnetometer(INT64_MIN, 10.0), now).implausible,
               Catch::Contains("beyond any clock"));
    pathfinder.on_measurement(test::magnetometer(now, 45.0), now);
    const MeasurementOutcome real = pathfinder.on_measurement(test::accelerometer(now, 0.0), now);
    REQUIRE(real.processed.size() == 1);
    CHECK(real.processed.front().state.estimate.x == 1.0);  // nothing integrated from the forged one
}

TEST_CASE("plausibility: before the clock's first tick nothing is refused as being in the future", "[plausibility]") {
    Pathfinder pathfinder(PathfinderSettings{});
    CHECK(pathfinder.on_measurement(test::magnetometer(1'000'000, 45.0), 0).implausible.empty());
}

TEST_CASE("commands: a resent request is answered again and not done twice", "[plausibility]") {
    Pathfinder pathfinder(PathfinderSettings{});
    REQUIRE(pathfinder.on_command({route_action::go_to, 2.0, 2.0, 41}).outcome.accepted);
    const CommandAnswer first = pathfinder.on_command({route_action::append, 3.0, 3.0, 42});
    const CommandAnswer again = pathfinder.on_command({route_action::append, 3.0, 3.0, 42});
    CHECK(first.outcome.accepted);
    CHECK_FALSE(first.repeated);
    CHECK(again.repeated);
    CHECK(again.outcome.message == first.outcome.message);
    CHECK(pathfinder.route().waypoints().size() == 2);
    // Without a request id (an old script) every command is done.
    pathfinder.on_command({route_action::append, 4.0, 4.0, 0});
    pathfinder.on_command({route_action::append, 4.0, 4.0, 0});
    CHECK(pathfinder.route().waypoints().size() == 4);
}

TEST_CASE("commands: a refusal says why and keeps the route", "[plausibility]") {
    Pathfinder pathfinder(PathfinderSettings{});
    REQUIRE(pathfinder.on_command({route_action::go_to, 2.0, 2.0, 1}).outcome.accepted);
    const CommandAnswer outside = pathfinder.on_command({route_action::go_to, 12.0, 3.0, 2});
    CHECK_FALSE(outside.outcome.accepted);
    CHECK_THAT(outside.outcome.message, Catch::Contains("outside the arena"));
    CHECK(pathfinder.route().waypoints().size() == 1);
}

TEST_CASE("plausibility: a clock that went back (a simulator started anew) is followed, not refused", "[plausibility]") {
    Pathfinder pathfinder(PathfinderSettings{});
    REQUIRE(pathfinder.on_command({route_action::go_to, 2.5, 3.5, 1}).outcome.accepted);
    for (int64_t utime = 50'000'000; utime <= 50'100'000; utime += 10'000) {
        pathfinder.on_measurement(test::magnetometer(utime, 45.0), utime);
        pathfinder.on_measurement(test::accelerometer(utime, 0.0), utime);
    }
    CHECK_FALSE(pathfinder.follow_clock(50'100'000).has_value());
    // The simulator starts again at 1 s: its measurements are older than every group seen.
    const auto reset = pathfinder.follow_clock(1'000'000);
    REQUIRE(reset.has_value());
    CHECK_THAT(*reset, Catch::Contains("the clock went back from utime 50100000 to 1000000"));
    pathfinder.on_measurement(test::magnetometer(1'000'000, 45.0), 1'000'000);
    const MeasurementOutcome taken = pathfinder.on_measurement(test::accelerometer(1'000'000, 0.0), 1'000'000);
    CHECK(taken.rejection.empty());
    CHECK(taken.processed.size() == 1);
    CHECK(pathfinder.route().waypoints().size() == 1);  // the route stays
    CHECK(pathfinder.check_sensors(1'200'000) == SensorWatch::Change::none);  // and it is watched from there
}

TEST_CASE("plausibility: two clocks on one bus go back thousands of times and are logged a few", "[plausibility]") {
    // The issue: "the clock went back" thousands of times in the log, with two simulators'
    // clocks taking turns. Each time is followed; the first and every 1000th are said.
    Pathfinder pathfinder(PathfinderSettings{});
    int said = 0;
    std::string last;
    for (int turn = 0; turn < 5000; ++turn) {
        const int64_t now = (turn % 2 ? 1'000'000 : 50'000'000) + turn * 10'000;
        if (const auto reset = pathfinder.follow_clock(now)) {
            ++said;
            last = *reset;
        }
        pathfinder.on_measurement(test::magnetometer(now, 45.0), now);
        pathfinder.on_measurement(test::accelerometer(now, 0.0), now);
    }
    CHECK(pathfinder.clock_resets() >= 2000);
    CHECK(said == 3);  // the 1st, 1000th and 2000th of 2499
    CHECK_THAT(last, Catch::Contains("(2000 times so far; so often: two simulators or two clocks on one bus?"));
}
