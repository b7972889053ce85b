// Each input of the estimate watched on its own, and what the status says about a silence.

#include "pathfinder.hpp"
#include "readings.hpp"
#include "sensor_problem.hpp"
#include "sensor_watch.hpp"

#include <catch2/catch.hpp>

using namespace diddy::pathfinder;
using Change = SensorWatch::Change;

namespace {

constexpr int64_t kStaleAfter = 500'000;

Sample both(int64_t utime) { return {utime, 10.0, 0.0}; }

}  // namespace

TEST_CASE("silence: nothing is silent before the first measurement", "[silence]") {
    SensorWatch watch(kStaleAfter);
    CHECK(watch.check(0) == Change::none);
    CHECK(watch.check(10'000'000) == Change::none);
    CHECK_FALSE(watch.stale());
    CHECK(watch.silences(10'000'000).empty());
}

TEST_CASE("silence: both inputs silent for more than stale_after is stale once", "[silence]") {
    SensorWatch watch(kStaleAfter);
    watch.observe("magnetometer", test::bearing_sample(1'000'000, 10.0), 1'000'000);
    watch.observe("accelerometer", test::acceleration_sample(1'000'000, 0.0), 1'000'000);
    CHECK(watch.check(1'500'000) == Change::none);  // exactly stale_after: still fine
    CHECK(watch.check(1'500'001) == Change::became_stale);
    CHECK(watch.check(1'700'000) == Change::none);  // reported once
    CHECK(watch.stale());
    const auto silent = watch.silences(1'612'000);
    REQUIRE(silent.size() == 2);
    CHECK(silent[0].input == Input::bearing);
    CHECK(silent[0].sensor == "magnetometer");
    CHECK(silent[0].silent_us == 612'000);
    CHECK(silent[1].input == Input::acceleration);
    CHECK(silent[1].sensor == "accelerometer");
}

TEST_CASE("silence: a silent compass is caught while the accelerometer goes on", "[silence]") {
    // The defect a user hit: the magnetometer stopped while the robot turned, the estimate
    // kept its last bearing and the robot turned on, because only "every sensor silent" counted.
    SensorWatch watch(kStaleAfter);
    for (int64_t utime = 1'000'000; utime <= 1'200'000; utime += 10'000) {
        watch.observe("magnetometer", test::bearing_sample(utime, 37.1), utime);
        watch.observe("accelerometer", test::acceleration_sample(utime, 0.0), utime);
    }
    for (int64_t utime = 1'210'000; utime <= 1'700'000; utime += 10'000) {
        watch.observe("accelerometer", test::acceleration_sample(utime, 0.0), utime);
        CHECK(watch.check(utime) == Change::none);
    }
    watch.observe("accelerometer", test::acceleration_sample(1'710'000, 0.0), 1'710'000);
    CHECK(watch.check(1'710'000) == Change::became_stale);
    const auto silent = watch.silences(1'710'000);
    REQUIRE(silent.size() == 1);
    CHECK(silent.front().input == Input::bearing);
    CHECK(silent.front().sensor == "magnetometer");
    CHECK(silent.front().silent_us == 510'000);
}

TEST_CASE("silence: an input that never came is silent from the first measurement on", "[silence]") {
    SensorWatch watch(kStaleAfter);
    for (int64_t utime = 1'000'000; utime <= 1'600'000; utime += 10'000) {
        watch.observe("accelerometer", test::acceleration_sample(utime, 0.0), utime);
    }
    CHECK(watch.check(1'600'000) == Change::became_stale);
    const auto silent = watch.silences(1'600'000);
    REQUIRE(silent.size() == 1);
    CHECK(silent.front().input == Input::bearing);
    CHECK(silent.front().sensor.empty());
}

TEST_CASE("silence: a fresh measurement ends it and a late old one does not", "[silence]") {
    SensorWatch watch(kStaleAfter);
    watch.observe("imu", both(1'000'000), 1'000'000);
    REQUIRE(watch.check(2'000'000) == Change::became_stale);
    CHECK(watch.observe("imu", both(1'100'000), 2'000'000) == Change::none);  // late, still old
    CHECK(watch.stale());
    CHECK(watch.observe("imu", both(1'950'000), 2'000'000) == Change::became_fresh);
    CHECK_FALSE(watch.stale());
    CHECK(watch.check(2'010'000) == Change::none);
}

TEST_CASE("silence: the bearing back does not end the silence of the acceleration", "[silence]") {
    SensorWatch watch(kStaleAfter);
    watch.observe("imu", both(1'000'000), 1'000'000);
    REQUIRE(watch.check(2'000'000) == Change::became_stale);
    CHECK(watch.observe("magnetometer", test::bearing_sample(2'000'000, 5.0), 2'000'000) == Change::none);
    CHECK(watch.stale());
    CHECK(watch.observe("accelerometer", test::acceleration_sample(2'000'000, 0.0), 2'000'000) ==
          Change::became_fresh);
}

TEST_CASE("silence: a paused clock never makes the data stale", "[silence]") {
    SensorWatch watch(kStaleAfter);
    watch.observe("imu", both(3'000'000), 3'000'000);
    for (int tick = 0; tick < 100; ++tick) {
        CHECK(watch.check(3'000'000) == Change::none);  // sim time does not move while paused
    }
}

TEST_CASE("silence: the pathfinder's stopped state keeps the estimate and the route", "[silence]") {
    Pathfinder pathfinder(PathfinderSettings{});
    REQUIRE(pathfinder.on_command({route_action::go_to, 2.5, 3.5}).outcome.accepted);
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
    CHECK(pathfinder.sensors_stale());  // the acceleration is still silent
    pathfinder.on_measurement(test::accelerometer(1'650'000, 0.0), 1'700'000);
    CHECK_FALSE(pathfinder.sensors_stale());
}

TEST_CASE("silence: the measurement that ends a silence says so", "[silence]") {
    Pathfinder pathfinder(PathfinderSettings{});
    pathfinder.on_measurement(test::magnetometer(1'000'000, 45.0), 1'000'000);
    pathfinder.on_measurement(test::accelerometer(1'000'000, 0.0), 1'000'000);
    REQUIRE(pathfinder.check_sensors(2'000'000) == Change::became_stale);
    pathfinder.on_measurement(test::magnetometer(2'000'000, 45.0), 2'000'000);
    const MeasurementOutcome back = pathfinder.on_measurement(test::accelerometer(2'000'000, 0.0), 2'000'000);
    CHECK(back.sensors_back);
    const MeasurementOutcome next = pathfinder.on_measurement(test::magnetometer(2'100'000, 45.0), 2'100'000);
    CHECK_FALSE(next.sensors_back);
}

TEST_CASE("silence problem: one silent sensor is named, and the robot is said to be stopped", "[silence]") {
    const std::string text = silence_problem({{Input::bearing, "magnetometer", 612'000}}, kStaleAfter, {});
    CHECK(text == "no bearing from 'magnetometer' for 612 ms (stale_after_ms = 500): robot stopped; the "
                  "acceleration still comes");
    CHECK(silence_problem({}, kStaleAfter, {}).empty());
    CHECK_THAT(silence_problem({{Input::bearing, "", 700'000}}, kStaleAfter, {}),
               Catch::StartsWith("no bearing (none has come yet) for 700 ms"));
}

TEST_CASE("silence problem: all silent blames what is missing, not diddy-dbwriter when it runs", "[silence]") {
    const std::vector<Silence> all = {{Input::bearing, "magnetometer", 800'000},
                                      {Input::acceleration, "accelerometer", 700'000}};
    CHECK_THAT(silence_problem(all, kStaleAfter, {}),
               Catch::StartsWith("no measurement for 700 ms (bearing from 'magnetometer', acceleration from "
                                 "'accelerometer')") &&
                   Catch::Contains("nothing on DIDDY_MEASUREMENT"));
    SourceFacts running{true, "/tmp/run.db", {WriterState::alive, 400'000}};
    const std::string sensors_silent = silence_problem(all, kStaleAfter, running);
    CHECK_THAT(sensors_silent, Catch::Contains("diddy-dbwriter on /tmp/run.db is running"));
    CHECK_THAT(sensors_silent, Catch::Contains("the sensors (or what feeds them) are silent"));
    SourceFacts gone{true, "/tmp/run.db", {WriterState::gone, 900'000}};
    CHECK_THAT(silence_problem(all, kStaleAfter, gone),
               Catch::Contains("no DIDDY_DB_COMMIT and no status from diddy-dbwriter on /tmp/run.db for 900 ms") &&
                   !Catch::Contains("sensors"));
    SourceFacts stopped{true, "/tmp/run.db", {WriterState::stopped, 100'000}};
    CHECK_THAT(silence_problem(all, kStaleAfter, stopped),
               Catch::Contains("diddy-dbwriter on /tmp/run.db has stopped") && Catch::Contains("start it again"));
    SourceFacts never{true, "/tmp/run.db", {WriterState::never_heard, 0}};
    CHECK_THAT(silence_problem(all, kStaleAfter, never), Catch::Contains("is it running (diddy-dbwriter --database"));
}
