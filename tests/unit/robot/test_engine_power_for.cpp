// The robot's power mapping (engine_power_for.hpp): each movement state's power, scaled by the
// lower of power_percent and the limit, rounded; an unknown state turns the engines off.

#include "engine_power_for.hpp"

#include <diddy/physical_state_t.hpp>

#include <catch2/catch.hpp>

using diddy::physical_state_t;
using diddy::robot::engine_power_for;

TEST_CASE("engine power: the thesis's five states at full power", "[engine power]") {
    const auto forward = engine_power_for(physical_state_t::FORWARD, 100.0, 100.0);
    CHECK((forward.left == 100 && forward.right == 100 && forward.known_state));
    const auto left = engine_power_for(physical_state_t::ROTATE_LEFT, 100.0, 100.0);
    CHECK((left.left == -100 && left.right == 100));
    const auto right = engine_power_for(physical_state_t::ROTATE_RIGHT, 100.0, 100.0);
    CHECK((right.left == 100 && right.right == -100));
    for (const int8_t still : {physical_state_t::STOPPED, physical_state_t::BREAKING}) {
        const auto power = engine_power_for(still, 100.0, 100.0);
        CHECK((power.left == 0 && power.right == 0 && power.known_state));
    }
}

TEST_CASE("engine power: scaled by the lower of power_percent and the limit, rounded", "[engine power]") {
    const auto by_percent = engine_power_for(physical_state_t::ROTATE_LEFT, 60.0, 100.0);
    CHECK((by_percent.left == -60 && by_percent.right == 60));
    const auto by_limit = engine_power_for(physical_state_t::FORWARD, 80.0, 33.3);
    CHECK((by_limit.left == 33 && by_limit.right == 33));
    CHECK(engine_power_for(physical_state_t::FORWARD, 100.0, 50.5).left == 51);  // half away from zero
    CHECK(engine_power_for(physical_state_t::ROTATE_LEFT, 100.0, 50.5).left == -51);
}

TEST_CASE("engine power: REVERSE, the safety layer's back-off, drives both sides backwards, scaled", "[engine power]") {
    const auto full = engine_power_for(physical_state_t::REVERSE, 100.0, 100.0);
    CHECK((full.left == -100 && full.right == -100 && full.known_state));
    const auto limited = engine_power_for(physical_state_t::REVERSE, 100.0, 50.0);
    CHECK((limited.left == -50 && limited.right == -50));
}

TEST_CASE("engine power: an unknown movement state turns the engines off", "[engine power]") {
    const auto power = engine_power_for(42, 100.0, 100.0);
    CHECK_FALSE(power.known_state);
    CHECK((power.left == 0 && power.right == 0));
}
