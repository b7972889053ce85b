#include "pathfinder.hpp"
#include "readings.hpp"
#include "stale_watch.hpp"

#include <catch2/catch.hpp>

using namespace diddy::pathfinder;
using Change = StaleWatch::Change;

TEST_CASE("stale: nothing is stale before the first measurement", "[stale]") {
    StaleWatch watch(500'000);
    CHECK(watch.check(0) == Change::none);
    CHECK(watch.check(10'000'000) == Change::none);
    CHECK_FALSE(watch.stale());
}

TEST_CASE("stale: silent for more than stale_after is stale once", "[stale]") {
    StaleWatch watch(500'000);
    CHECK(watch.observe(1'000'000, 1'000'000) == Change::none);
    CHECK(watch.check(1'500'000) == Change::none);  // exactly stale_after: still fine
    CHECK(watch.check(1'500'001) == Change::became_stale);
    CHECK(watch.stale());
    CHECK(watch.silence_us(1'612'000) == 612'000);
    CHECK(watch.check(1'700'000) == Change::none);  // reported once
    CHECK(watch.stale());
}

TEST_CASE("stale: a fresh measurement ends it and a late old one does not", "[stale]") {
    StaleWatch watch(500'000);
    watch.observe(1'000'000, 1'000'000);
    REQUIRE(watch.check(2'000'000) == Change::became_stale);
    CHECK(watch.observe(1'100'000, 2'000'000) == Change::none);  // late, still old
    CHECK(watch.stale());
    CHECK(watch.observe(1'950'000, 2'000'000) == Change::became_fresh);
    CHECK_FALSE(watch.stale());
    CHECK(watch.check(2'010'000) == Change::none);
}

TEST_CASE("stale: a paused clock never makes the data stale", "[stale]") {
    StaleWatch watch(500'000);
    watch.observe(3'000'000, 3'000'000);
    for (int tick = 0; tick < 100; ++tick) {
        CHECK(watch.check(3'000'000) == Change::none);  // sim time does not move while paused
    }
}

TEST_CASE("stale: the pathfinder's stopped state keeps the estimate and the route", "[stale]") {
    Pathfinder pathfinder(PathfinderSettings{});
    REQUIRE(pathfinder.on_command({route_action::go_to, 2.5, 3.5}).accepted);
    pathfinder.on_measurement(test::magnetometer(1'000'000, 45.0), 1'000'000);
    pathfinder.on_measurement(test::accelerometer(1'000'000, 0.0), 1'000'000);
    CHECK(pathfinder.check_sensors(1'400'000) == Change::none);
    CHECK(pathfinder.check_sensors(1'600'000) == Change::became_stale);
    CHECK(pathfinder.sensors_stale());
    const PhysicalState stopped = pathfinder.stopped_state(1'600'000);
    CHECK(stopped.utime == 1'600'000);
    CHECK(stopped.movement_state == MovementState::stopped);
    CHECK(stopped.estimate.bearing_deg == 45.0);
    REQUIRE(stopped.destination.has_value());

    pathfinder.on_measurement(test::magnetometer(1'650'000, 45.0), 1'700'000);
    CHECK_FALSE(pathfinder.sensors_stale());
}

TEST_CASE("stale: the measurement that ends a stale period says so", "[stale]") {
    Pathfinder pathfinder(PathfinderSettings{});
    pathfinder.on_measurement(test::magnetometer(1'000'000, 45.0), 1'000'000);
    REQUIRE(pathfinder.check_sensors(2'000'000) == Change::became_stale);
    const MeasurementOutcome back = pathfinder.on_measurement(test::magnetometer(2'000'000, 45.0), 2'000'000);
    CHECK(back.sensors_back);
    const MeasurementOutcome next = pathfinder.on_measurement(test::magnetometer(2'100'000, 45.0), 2'100'000);
    CHECK_FALSE(next.sensors_back);
}
