// A robot that stands is known to stand: with the engines off and no acceleration measured
// for still_after_ms, the velocity estimate is 0, so a velocity left over from one late
// sample cannot keep the robot braking for ever. Not sooner, and never with engines on.

#include "pathfinder.hpp"
#include "readings.hpp"
#include "standstill.hpp"

#include <catch2/catch.hpp>

using namespace diddy::pathfinder;

namespace {

constexpr int64_t kStep = 10'000;  // 10 ms, the simulator's step
constexpr int64_t kStart = 5'000'000;

// One group of both sensors at `utime`; the states it produced.
std::vector<ProcessedGroup> step(Pathfinder& pathfinder, int64_t utime, double acceleration) {
    pathfinder.on_measurement(test::magnetometer(utime, 90.0), utime);
    return pathfinder.on_measurement(test::accelerometer(utime, acceleration), utime).processed;
}

}  // namespace

TEST_CASE("standstill: engines off and nothing measured for still_after_ms", "[standstill]") {
    Standstill standstill(StandstillSettings{0.01, 500'000});
    CHECK_FALSE(standstill.observe(MovementState::breaking, test::acceleration_sample(kStart, 0.0)));
    CHECK_FALSE(standstill.observe(MovementState::breaking, test::acceleration_sample(kStart + 499'999, 0.005)));
    CHECK(standstill.observe(MovementState::breaking, test::acceleration_sample(kStart + 500'000, -0.005)));
    CHECK(standstill.observe(MovementState::stopped, test::acceleration_sample(kStart + 600'000, 0.0)));
    // A group with no acceleration says nothing.
    CHECK_FALSE(standstill.observe(MovementState::stopped, test::bearing_sample(kStart + 610'000, 90.0)));
    CHECK(standstill.observe(MovementState::stopped, test::acceleration_sample(kStart + 620'000, 0.0)));
}

TEST_CASE("standstill: a deceleration, or engines on, starts the wait again", "[standstill]") {
    Standstill standstill(StandstillSettings{0.01, 500'000});
    standstill.observe(MovementState::breaking, test::acceleration_sample(kStart, 0.0));
    // Told to brake at full speed, the robot decelerates once the command reached it.
    CHECK_FALSE(standstill.observe(MovementState::breaking, test::acceleration_sample(kStart + 400'000, -1.0)));
    CHECK_FALSE(standstill.observe(MovementState::breaking, test::acceleration_sample(kStart + 600'000, 0.0)));
    CHECK(standstill.observe(MovementState::breaking, test::acceleration_sample(kStart + 1'100'000, 0.0)));
    // Cruising at top speed measures nothing either: with the engines on it never counts.
    for (int64_t t = 0; t <= 2'000'000; t += kStep) {
        CHECK_FALSE(standstill.observe(MovementState::forward, test::acceleration_sample(kStart + 2'000'000 + t, 0.0)));
    }
}

TEST_CASE("standstill: a velocity left over from a missed sample no longer keeps the robot braking",
          "[standstill]") {
    Pathfinder pathfinder(PathfinderSettings{});
    int64_t utime = kStart;
    step(pathfinder, utime, 0.0);
    // One step of acceleration with no deceleration to match (it came too late for its
    // group, say): 0.12 m/s^2 for 10 ms leaves 0.0012 m/s, above moving_threshold_mps.
    step(pathfinder, utime += kStep, 0.12);
    auto states = step(pathfinder, utime += kStep, 0.0);
    REQUIRE(states.size() == 1);
    CHECK(states.back().state.movement_state == MovementState::breaking);
    const double left_over = states.back().state.estimate.velocity_mps;
    CHECK(left_over > 0.001);
    // The robot stands: nothing measured. Within still_after_ms it still counts as moving...
    for (int i = 0; i < 40; ++i) states = step(pathfinder, utime += kStep, 0.0);
    CHECK(states.back().state.movement_state == MovementState::breaking);
    CHECK(states.back().state.estimate.velocity_mps == left_over);
    // ...after it, it stands, and stays standing.
    for (int i = 0; i < 20; ++i) states = step(pathfinder, utime += kStep, 0.0);
    CHECK(states.back().state.estimate.velocity_mps == 0.0);
    CHECK(states.back().state.movement_state == MovementState::stopped);
    const double x = states.back().state.estimate.x;
    for (int i = 0; i < 100; ++i) states = step(pathfinder, utime += kStep, 0.0);
    CHECK(states.back().state.estimate.x == x);  // no more drift
}
