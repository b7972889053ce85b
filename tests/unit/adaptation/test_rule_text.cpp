// The small language: every condition and action kind, and a message for each mistake.

#include "rule_text.hpp"

#include <diddy/component_status_t.hpp>

#include "states.hpp"

#include <catch2/catch.hpp>

using namespace diddy::adaptation;
using Catch::Matchers::Contains;

TEST_CASE("rule text: a field compared with a number", "[rule_text]") {
    const Condition condition = parse_condition("  DIDDY_MEASUREMENT[magnetometer].bearing >= -5.5 ");
    REQUIRE(condition.kind == Condition::Kind::field);
    CHECK(condition.field.channel == "DIDDY_MEASUREMENT");
    CHECK(condition.field.sensor == "magnetometer");
    CHECK(condition.field.field == "bearing");
    CHECK(condition.field.comparison == Comparison::greater_equal);
    CHECK(condition.field.threshold == -5.5);
    for (const auto& [text, comparison] : std::vector<std::pair<std::string, Comparison>>{
             {"DIDDY_BATTERY.volts < 1", Comparison::less}, {"DIDDY_BATTERY.volts<=1", Comparison::less_equal},
             {"DIDDY_BATTERY.volts > 1", Comparison::greater}, {"DIDDY_BATTERY.volts == 1", Comparison::equal},
             {"DIDDY_BATTERY.volts != 1", Comparison::not_equal}}) {
        CHECK(parse_condition(text).field.comparison == comparison);
        CHECK(parse_condition(text).field.sensor.empty());
    }
}

TEST_CASE("rule text: a silence in ms or s", "[rule_text]") {
    const Condition ms = parse_condition("DIDDY_RAW_MAG[sim_mag] silent 300 ms");
    REQUIRE(ms.kind == Condition::Kind::silence);
    CHECK(ms.silence.channel == "DIDDY_RAW_MAG");
    CHECK(ms.silence.sensor == "sim_mag");
    CHECK(ms.silence.silent_us == 300'000);
    CHECK(parse_condition("DIDDY_CLOCK silent 1.5 s").silence.silent_us == 1'500'000);
    CHECK_THROWS_WITH(parse_condition("DIDDY_CLOCK silent 0 ms"), Contains("from 1 ms to a day"));
    CHECK_THROWS_WITH(parse_condition("DIDDY_CLOCK silent soon ms"), Contains("not a finite number"));
}

TEST_CASE("rule text: an instance's state, on a host or every one", "[rule_text]") {
    const Condition failed = parse_condition("magnetometer@sim is FAILED");
    REQUIRE(failed.kind == Condition::Kind::state);
    CHECK(failed.state.target == InstanceRef{"magnetometer", "sim"});
    CHECK(failed.state.state == state::failed);
    CHECK_FALSE(failed.state.negated);
    const Condition not_active = parse_condition("pathfinder is not active");
    CHECK(not_active.state.negated);
    CHECK(not_active.state.state == state::active);
    CHECK(not_active.state.target.host.empty());
    CHECK(parse_condition("* is FAILED").has_wildcard());
    CHECK_FALSE(failed.has_wildcard());
    CHECK_THROWS_WITH(parse_condition("robot is BROKEN"), Contains("'BROKEN' is no state"));
    CHECK_THROWS_WITH(parse_condition("the battery is low-ish <"), Contains("expected e.g."));
}

TEST_CASE("rule text: every action", "[rule_text]") {
    CHECK(parse_action("mode degraded").mode == "degraded");
    const Action stop = parse_action("stop magnetometer@sim");
    CHECK(stop.kind == Action::Kind::stop);
    CHECK(stop.target == InstanceRef{"magnetometer", "sim"});
    CHECK(parse_action("start mag_b").target == InstanceRef{"mag_b", ""});
    CHECK(parse_action("reload robot").kind == Action::Kind::reload);
    CHECK(parse_action("uninstall mag_b@sim").kind == Action::Kind::uninstall);
    const Action install = parse_action("install mag_c=build/components/magnetometer.so@sim");
    CHECK(install.kind == Action::Kind::install);
    CHECK(install.target == InstanceRef{"mag_c", "sim"});
    CHECK(install.path == "build/components/magnetometer.so");
    const Action plain = parse_action("install /opt/x@y/lib.so");  // an @ inside a path is the path's
    CHECK(plain.path == "/opt/x@y/lib.so");
    CHECK(plain.target.host.empty());
    CHECK(parse_action("cancel_route").kind == Action::Kind::cancel_route);
    CHECK(parse_action("limit_power 50").percent == 50.0);
    CHECK(parse_action("log the battery is low").kind == Action::Kind::log);
    CHECK(parse_action("start {instance}@{host}").target == InstanceRef{"{instance}", "{host}"});
    CHECK_THROWS_WITH(parse_action("limit_power 150"), Contains("from 0 to 100"));
    CHECK_THROWS_WITH(parse_action("restart robot"), Contains("unknown action"));
    CHECK_THROWS_WITH(parse_action("stop"), Contains("stop what?"));
    CHECK_THROWS_WITH(parse_action("stop a b"), Contains("NAME@HOST"));
    CHECK_THROWS_WITH(parse_action("mode"), Contains("expected 'mode NAME'"));
}
