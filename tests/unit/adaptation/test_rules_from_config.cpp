// Reading the rules: what is right is read, and every mistake names the rule and the fix.

#include "config_text.hpp"

#include <catch2/catch.hpp>

using namespace diddy::adaptation;
using diddy::adaptation::test::settings_from;
using Catch::Matchers::Contains;

namespace {

const std::string kModes = R"(
initial_mode = "normal"
[modes]
normal = ["magnetometer", "pathfinder", "robot"]
degraded = ["mag_b@sim", "pathfinder", "robot"]
)";

}  // namespace

TEST_CASE("rules from config: modes, rules, holds, limits and actions", "[rules_from_config]") {
    const AdaptationSettings settings = settings_from(kModes + R"(
[[rule]]
name = "fallback"
when = "DIDDY_RAW_MAG[sim_mag] silent 300 ms"
for_ms = 100
cooldown_ms = 1000
do = ["mode degraded", "log compass A silent"]
on_clear = "mode normal"

[[rule]]
name = "battery"
when = { all = ["DIDDY_BATTERY.volts < 10.8", { any = ["robot is ACTIVE", "pathfinder is ACTIVE"] }] }
clear_when = "DIDDY_BATTERY.volts > 11.2"
clear_for_ms = 2000
max_fires = 3
per_s = 60
do = ["limit_power 50"]
)");
    REQUIRE(settings.modes.size() == 2);
    CHECK(settings.initial_mode == "normal");
    CHECK(settings.mode("degraded")->instances[0] == InstanceRef{"mag_b", "sim"});
    REQUIRE(settings.rules.size() == 2);
    const Rule& fallback = settings.rules[0];
    CHECK(fallback.hold_us == 100'000);
    CHECK(fallback.cooldown_us == 1'000'000);
    REQUIRE(fallback.actions.size() == 2);
    CHECK(fallback.actions[0].kind == Action::Kind::mode);
    REQUIRE(fallback.clear_actions.size() == 1);
    CHECK(fallback.clear_actions[0].mode == "normal");
    const Rule& battery = settings.rules[1];
    CHECK(battery.when.kind == Condition::Kind::all);
    CHECK(battery.when.children[1].kind == Condition::Kind::any);
    REQUIRE(battery.clear_when.has_value());
    CHECK(battery.clear_hold_us == 2'000'000);
    CHECK(battery.max_fires == 3);
    CHECK(battery.window_us == 60'000'000);
    CHECK_FALSE(settings.dry_run);
    CHECK(settings.check_period_us == 10'000);
}

TEST_CASE("rules from config: every mistake is refused with the rule and the fix", "[rules_from_config]") {
    const std::vector<std::pair<std::string, std::string>> mistakes{
        {R"([[rule]]
name = "r"
when = "DIDDY_NOWHERE.volts < 1"
do = "log x")", "rule 'r' when 'DIDDY_NOWHERE.volts < 1': unknown channel DIDDY_NOWHERE; the channels a rule can watch: DIDDY_RAW_MAG"},
        {R"([[rule]]
name = "r"
when = "DIDDY_BATTERY.amps < 1"
do = "log x")", "battery_t has no numeric field 'amps'; its fields: volts"},
        {R"([[rule]]
name = "r"
when = "DIDDY_PHYSICAL_STATE[a].velocity > 1"
do = "log x")", "physical_state_t names no sender"},
        {R"([[rule]]
name = "r"
when = "DIDDY_BATTERY.volts < 1"
do = "mode nowhere")", "no mode named 'nowhere'"},
        {R"([[rule]]
name = "r"
when = "DIDDY_BATTERY.volts < 1"
do = "reboot")", "unknown action"},
        {R"([[rule]]
name = "r"
when = "DIDDY_BATTERY.volts < 1"
do = "stop adaptation")", "would stop the adaptation component adaptation itself"},
        {R"([[rule]]
name = "r"
when = "DIDDY_BATTERY.volts < 1"
do = "start {instance}")", "this rule's condition has no \"*\""},
        {R"([[rule]]
name = "r"
when = "DIDDY_BATTERY.volts < 1"
dooo = "log x")", "rule 'r': unknown key 'dooo'"},
        {R"([[rule]]
name = "r"
when = "DIDDY_BATTERY.volts < 1")", "rule 'r': no `do`"},
        {R"([[rule]]
when = "DIDDY_BATTERY.volts < 1"
do = "log x")", "rule '#1': every rule needs a name"},
        {R"([[rule]]
name = "r"
when = "DIDDY_BATTERY.volts < 1"
max_fires = 3
do = "log x")", "max_fires: needs per_s"},
        {R"([[rule]]
name = "r"
when = "DIDDY_BATTERY.volts < 1"
for_ms = -5
do = "log x")", "for_ms: expected a number of milliseconds"},
        {R"([[rule]]
name = "r"
when = { most = ["DIDDY_BATTERY.volts < 1"] }
do = "log x")", "{ all = [...] } or { any = [...] }"},
        {R"([[rule]]
name = "r"
when = "DIDDY_BATTERY.volts < 1"
do = "log x"
[[rule]]
name = "r"
when = "DIDDY_BATTERY.volts < 2"
do = "log y")", "two rules have this name"},
        {R"(initial_mode = "fast")", "initial_mode = \"fast\": no such mode"},
        {R"([modes]
normal = ["adaptation", "robot"])", "is the adaptation component itself"},
        {R"([modes]
normal = ["* "])", "a mode names instances one by one"},
    };
    for (const auto& [text, expected] : mistakes) {
        INFO(text);
        CHECK_THROWS_WITH(settings_from(text), Contains(expected) && Contains("config [adaptation]"));
    }
}

TEST_CASE("rules from config: no rules and no initial_mode is an idle adaptation, which says how to add rules",
          "[rules_from_config]") {
    // What `diddy-host --load build/components/*.so` gives it: no table at all.
    for (const std::string text : {"", "dry_run = true", "[modes]\nnormal = [\"robot\"]"}) {
        INFO(text);
        const AdaptationSettings settings = settings_from(text);
        CHECK(settings.rules.empty());
        CHECK_THAT(idle_notice(settings, "adaptation"),
                   Contains("no rules configured: idle") && Contains("add [[adaptation.rule]] tables") &&
                       Contains("docs/adaptation.md"));
    }
    CHECK(idle_notice(settings_from(kModes), "adaptation").empty());  // an initial mode to switch to
    CHECK(idle_notice(settings_from(R"([[rule]]
name = "r"
when = "DIDDY_BATTERY.volts < 1"
do = "log x")"), "adaptation").empty());
}
