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
    PowerLog log;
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
    PowerLog log;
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

TEST_CASE("power log: forgetting keeps the one in effect at the utime", "[power log]") {
    PowerLog log;
    log.record(100, a);
    log.record(200, b);
    log.record(300, c);
    log.forget_before(250);  // 100 goes, 200 (in effect at 250) stays
    CHECK(log.in_effect_at(150) == off);
    CHECK(log.in_effect_at(250) == b);
    CHECK(log.in_effect_at(300) == c);
    log.forget_before(300);  // exactly at c: b goes and c stays
    CHECK(log.in_effect_at(299) == off);
    CHECK(log.in_effect_at(300) == c);
    log.forget_before(1'000'000);  // far beyond: the one in effect stays
    CHECK(log.size() == 1);
    CHECK(log.in_effect_at(1'000'000) == c);
    log.clear();
    CHECK_FALSE(log.newest().has_value());
    CHECK(log.in_effect_at(60'000) == off);
}

TEST_CASE("power log: powers far ahead of the estimate are kept up to max_powers", "[power log]") {
    // A replay's powers come straight off the bus while its measurements come through the
    // whiteboard, seconds behind: a newer power must not push out the ones still to be used.
    PowerLog log;
    log.record(100, a);
    log.record(200, b);
    log.record(60'000'000, c);
    CHECK(log.in_effect_at(150) == a);
    CHECK(log.in_effect_at(250) == b);
    for (int64_t i = 0; i < static_cast<int64_t>(PowerLog::max_powers); ++i) log.record(100'000'000 + i, d);
    CHECK(log.size() == PowerLog::max_powers);
    CHECK(log.in_effect_at(250) == off);  // the oldest went first
    CHECK(log.in_effect_at(100'000'000) == d);
}

TEST_CASE("pathfinder: a replay predicts with its powers also when they run far ahead of its measurements", "[power log]") {
    PathfinderSettings settings;
    settings.estimator.kind = EstimatorKind::fused;
    Pathfinder ahead(settings), in_time(settings);
    const int64_t now = 50'000'000;
    // The robot drove forward from `now` on; the one pathfinder hears its powers for the next
    // 5 s before any measurement (the 1 s check against the clock aside: the clock is replayed
    // with the powers), the other each just before its measurements.
    for (int64_t step = 0; step < 500; ++step) {
        const int64_t utime = now + step * 10'000;
        REQUIRE_FALSE(ahead.on_engine_power(utime, {100.0, 100.0}, utime).has_value());
    }
    for (int64_t step = 0; step < 500; ++step) {
        const int64_t utime = now + step * 10'000;
        REQUIRE_FALSE(in_time.on_engine_power(utime, {100.0, 100.0}, utime).has_value());
        for (Pathfinder* pathfinder : {&ahead, &in_time}) {
            pathfinder->on_measurement(test::magnetometer(utime, 90.0), utime);
            pathfinder->on_measurement(test::accelerometer(utime, 0.0), utime);
        }
    }
    CHECK(in_time.estimate().velocity_mps > 0.03);  // it drove (the still accelerometer holds it back a little)
    CHECK(ahead.estimate().x == in_time.estimate().x);
    CHECK(ahead.estimate().velocity_mps == in_time.estimate().velocity_mps);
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
