// Judging conditions against what was heard: fields, silences, states, all and any.

#include "rule_text.hpp"
#include "world.hpp"

#include <diddy/component_status_t.hpp>

#include "states.hpp"

#include <catch2/catch.hpp>

using namespace diddy::adaptation;
using Catch::Matchers::Contains;

namespace {

constexpr int64_t kMs = 1000;
using diddy::component_status_t;

Observation battery(double volts) { return {0, "sim", {{"volts", volts}}}; }

}  // namespace

TEST_CASE("world: a field holds from the message that made it true", "[world]") {
    World world(0);
    const Condition low = parse_condition("DIDDY_BATTERY.volts < 10.8");
    CHECK_FALSE(world.holds_since(low, {}, 0));  // never heard: no value to compare
    world.observe("DIDDY_BATTERY", battery(11.0), 1000 * kMs);
    CHECK_FALSE(world.holds_since(low, {}, 1000 * kMs));
    world.observe("DIDDY_BATTERY", battery(10.7), 2000 * kMs);
    CHECK(world.holds_since(low, {}, 2100 * kMs) == 2000 * kMs);
    CHECK(world.explain(low, {}, 2100 * kMs) == "DIDDY_BATTERY.volts = 10.7 (< 10.8)");
    // A sender in brackets selects it; another sender's message does not count.
    const Condition other = parse_condition("DIDDY_BATTERY[thunderborg].volts < 10.8");
    CHECK_FALSE(world.holds_since(other, {}, 2100 * kMs));
}

TEST_CASE("world: a silence holds from the last message plus its duration", "[world]") {
    World world(5000 * kMs);
    const Condition silent = parse_condition("DIDDY_RAW_MAG[sim_mag] silent 300 ms");
    CHECK_FALSE(world.holds_since(silent, {}, 5299 * kMs));
    CHECK(world.holds_since(silent, {}, 5300 * kMs) == 5300 * kMs);  // never heard: counted from the start
    world.observe("DIDDY_RAW_MAG", {0, "sim_mag", {}}, 20'000 * kMs);
    world.observe("DIDDY_RAW_MAG", {0, "sim_mag_b", {}}, 20'500 * kMs);  // the other sensor goes on
    CHECK_FALSE(world.holds_since(silent, {}, 20'299 * kMs));
    CHECK(world.holds_since(silent, {}, 20'450 * kMs) == 20'300 * kMs);
    CHECK_THAT(world.explain(silent, {}, 20'450 * kMs), Contains("DIDDY_RAW_MAG[sim_mag] silent 450 ms"));
    // Without a sender, any sender's message breaks the silence.
    CHECK_FALSE(world.holds_since(parse_condition("DIDDY_RAW_MAG silent 300 ms"), {}, 20'700 * kMs));
}

TEST_CASE("world: states from host statuses, with the own host and wildcards", "[world]") {
    World world(0);
    world.set_own_host("sim");
    world.host_status("sim",
                      {{"magnetometer", {state::active, 0, ""}},
                       {"robot", {state::failed, 0, "a handler threw: boom"}}},
                      100 * kMs);
    world.host_status("other", {{"robot", {state::active, 0, ""}}}, 150 * kMs);
    CHECK(world.holds_since(parse_condition("robot is FAILED"), {}, 200 * kMs) == 100 * kMs);
    CHECK_FALSE(world.holds_since(parse_condition("robot@other is FAILED"), {}, 200 * kMs));
    CHECK(world.holds_since(parse_condition("mag_b is not ACTIVE"), {}, 200 * kMs));  // not installed: not ACTIVE
    CHECK_FALSE(world.holds_since(parse_condition("mag_b is FAILED"), {}, 200 * kMs));
    CHECK_THAT(world.explain(parse_condition("robot is FAILED"), {}, 200 * kMs),
               Contains("robot@sim is FAILED (a handler threw: boom)"));
    // The state keeps the time it was first seen.
    world.host_status("sim", {{"robot", {state::failed, 0, ""}}}, 900 * kMs);
    CHECK(world.holds_since(parse_condition("robot is FAILED"), {}, 1000 * kMs) == 100 * kMs);

    const Condition any_failed = parse_condition("* is FAILED");
    const auto matches = world.matches(any_failed);  // on the own host only: "*" without @
    REQUIRE(matches.size() == 1);
    CHECK(matches[0].instance == InstanceRef{"robot", "sim"});
    CHECK(world.matches(parse_condition("*@* is FAILED")).size() == 2);
    CHECK(world.holds_since(any_failed, matches[0], 1000 * kMs));
}

TEST_CASE("world: all holds from the last to begin, any from the first", "[world]") {
    World world(0);
    world.observe("DIDDY_BATTERY", battery(10.0), 100 * kMs);
    world.observe("DIDDY_PHYSICAL_STATE", {0, "", {{"velocity", 0.07}}}, 300 * kMs);
    Condition all;
    all.kind = Condition::Kind::all;
    all.children = {parse_condition("DIDDY_BATTERY.volts < 10.8"), parse_condition("DIDDY_PHYSICAL_STATE.velocity > 0.05")};
    Condition any = all;
    any.kind = Condition::Kind::any;
    CHECK(world.holds_since(all, {}, 400 * kMs) == 300 * kMs);
    CHECK(world.holds_since(any, {}, 400 * kMs) == 100 * kMs);
    world.observe("DIDDY_PHYSICAL_STATE", {0, "", {{"velocity", 0.01}}}, 500 * kMs);
    CHECK_FALSE(world.holds_since(all, {}, 600 * kMs));
    CHECK(world.holds_since(any, {}, 600 * kMs) == 100 * kMs);
}
