// The engine powers by the utime of the physical state each answered.

#include "pathfinder.hpp"
#include "power_log.hpp"
#include "readings.hpp"

#include <catch2/catch.hpp>

using namespace diddy::pathfinder;
using Catch::Matchers::Contains;

namespace {

const CommandedPower a{100.0, 100.0};
const CommandedPower b{-100.0, 100.0};
const CommandedPower c{100.0, -100.0};
const CommandedPower d{50.0, 50.0};
const CommandedPower off{};

}  // namespace

TEST_CASE("power log: the power in effect is the newest at or before the utime", "[power log]") {
    PowerLog log(1'000'000);
    CHECK(log.in_effect_at(500) == off);  // nothing known: off
    CHECK_FALSE(log.newest().has_value());
    log.record(100, a);
    log.record(300, c);
    log.record(200, b);  // out of order: into its place
    CHECK(log.in_effect_at(std::nullopt) == off);
    CHECK(log.in_effect_at(99) == off);
    CHECK(log.in_effect_at(100) == a);
    CHECK(log.in_effect_at(199) == a);
    CHECK(log.in_effect_at(200) == b);
    CHECK(log.in_effect_at(299) == b);
    CHECK(log.in_effect_at(300) == c);
    CHECK(log.in_effect_at(1'000'000'000) == c);
    REQUIRE(log.newest().has_value());
    CHECK(log.newest()->first == 300);
    CHECK(log.newest()->second == c);
}

TEST_CASE("power log: a power for the same utime replaces it", "[power log]") {
    PowerLog log(1'000'000);
    CHECK(log.record(100, a));         // new: what was known for 100 changed
    CHECK(log.record(200, b));
    CHECK_FALSE(log.record(200, b));   // the same again: nothing changed
    CHECK(log.record(100, d));
    CHECK(log.in_effect_at(150) == d);
    CHECK(log.in_effect_at(200) == b);
    log.record(200, off);
    CHECK(log.in_effect_at(250) == off);
    CHECK(log.newest()->first == 200);
}

TEST_CASE("power log: pruning keeps the one in effect at the horizon", "[power log]") {
    PowerLog log(1000);
    log.record(100, a);
    log.record(200, b);
    log.record(300, c);
    log.record(1250, d);  // horizon 250: 100 goes, 200 (in effect at 250) stays
    CHECK(log.in_effect_at(150) == off);
    CHECK(log.in_effect_at(250) == b);
    CHECK(log.in_effect_at(300) == c);
    log.record(1300, a);  // horizon 300: exactly at c, so b goes and c stays
    CHECK(log.in_effect_at(299) == off);
    CHECK(log.in_effect_at(300) == c);
    CHECK(log.in_effect_at(1299) == d);
    // A much newer power: all but the one in effect at its horizon (49'000) go.
    log.record(50'000, b);
    CHECK(log.in_effect_at(1299) == off);
    CHECK(log.in_effect_at(49'999) == a);
    CHECK(log.in_effect_at(50'000) == b);
    // One older than the horizon is of no interval still to predict: forgotten at once.
    log.record(10, d);
    CHECK(log.in_effect_at(10) == off);
    CHECK(log.in_effect_at(1300) == a);
    log.clear();
    CHECK_FALSE(log.newest().has_value());
    CHECK(log.in_effect_at(60'000) == off);
}

TEST_CASE("pathfinder: an engine power that cannot be the robot's is refused and changes nothing", "[power log]") {
    PathfinderSettings settings;
    settings.estimator.kind = EstimatorKind::fused;
    Pathfinder pathfinder(settings);
    const int64_t now = 50'000'000;
    const auto beyond = pathfinder.on_engine_power(now, {150.0, 100.0}, now);
    REQUIRE(beyond.has_value());
    CHECK_THAT(*beyond, Contains("150") && Contains("beyond +-100 %"));
    const auto ahead = pathfinder.on_engine_power(now + 5'000'000, {100.0, 100.0}, now);
    REQUIRE(ahead.has_value());
    CHECK_THAT(*ahead, Contains("5000 ms ahead of the clock (max_ahead_ms = 1000)"));
    const auto behind = pathfinder.on_engine_power(now - 60'000'000, {100.0, 100.0}, now);
    REQUIRE(behind.has_value());
    CHECK_THAT(*behind, Contains("behind the clock (max_behind_ms = 10000)"));
    CHECK_FALSE(pathfinder.on_engine_power(now, {-100.0, 100.0}, now).has_value());

    // Only the accepted one is in effect: the estimate turns left (the bearing falls below the
    // compass's 90 before the compass pulls it back) and does not drive (the refused ones would).
    pathfinder.on_measurement(test::magnetometer(now, 90.0), now);
    pathfinder.on_measurement(test::accelerometer(now, 0.0), now);
    pathfinder.on_measurement(test::magnetometer(now + 10'000, 90.0), now + 10'000);
    pathfinder.on_measurement(test::accelerometer(now + 10'000, 0.0), now + 10'000);
    CHECK(pathfinder.estimate().velocity_mps == 0.0);
    CHECK(pathfinder.estimate().bearing_deg < 90.0);
    CHECK(pathfinder.estimate().bearing_deg > 89.7);
}
