// The fake world: a board's outputs move the simulator's robot, and its motion reaches the chips.

#include "fake_world.hpp"

#include "boards/thunderborg.hpp"

#include <catch2/catch.hpp>

using namespace diddy;
using Catch::Matchers::WithinAbs;

TEST_CASE("the fake world drives forward with the board's outputs through the DiddyBorg's wiring") {
    auto bus = std::make_shared<hw::fakes::FakeI2cBus>("fake:world-test");
    fakes::FakeWorld world(bus, {});
    hw::ThunderBorg board(*bus, 0x15);
    REQUIRE_FALSE(board.set_motor(1, 0.5));   // right side forward
    REQUIRE_FALSE(board.set_motor(2, -0.5));  // left side forward: mounted the other way
    fakes::FakeWorldStep step;
    for (int i = 1; i <= 100; ++i) step = world.step(i * 10'000);
    // 127/255 of 0.5 rounds to 100 %: the thesis's FORWARD, 0.01 m/s^2 for 1 s.
    CHECK(step.power == simulator::EnginePower{100, 100});
    CHECK_THAT(step.output.pose.velocity_mps, WithinAbs(0.01, 1e-9));
    CHECK_THAT(step.output.pose.bearing_deg, WithinAbs(90.0, 1e-9));
    CHECK(step.output.pose.x_m > 1.0);
}

TEST_CASE("the fake world turns in place on ROTATE_LEFT and stops with the board") {
    auto bus = std::make_shared<hw::fakes::FakeI2cBus>("fake:world-test2");
    fakes::FakeWorld world(bus, {});
    hw::ThunderBorg board(*bus, 0x15);
    REQUIRE_FALSE(board.set_motor(1, 0.5));
    REQUIRE_FALSE(board.set_motor(2, 0.5));  // minus the left's -0.5
    fakes::FakeWorldStep step;
    for (int i = 1; i <= 100; ++i) step = world.step(i * 10'000);
    CHECK(step.power == simulator::EnginePower{-100, 100});
    CHECK_THAT(step.output.pose.bearing_deg, WithinAbs(90.0 - 23.0, 1e-6));
    REQUIRE_FALSE(board.all_off());
    step = world.step(101 * 10'000);
    CHECK(step.power == simulator::EnginePower{0, 0});
}
