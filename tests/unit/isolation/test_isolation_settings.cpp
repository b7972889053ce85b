// The host's part of an instance's table: `isolated` and [NAME.isolation]
// (core/host/isolation/isolation_settings.hpp). Every mistake names its key and the fix.

#include "isolation/isolation_settings.hpp"

#include <catch2/catch.hpp>

using namespace diddy::host::isolation;
using namespace std::chrono_literals;
using diddy::Config;
using diddy::ConfigError;
using Catch::Contains;

namespace {

InstanceConfig split(const std::string& toml_text, const std::string& section = "crasher") {
    return split_instance_config(Config(section, toml::parse(toml_text)));
}

// The message of the ConfigError that split() throws ("" when it throws none).
std::string refusal(const std::string& toml_text) {
    try {
        split(toml_text);
    } catch (const ConfigError& error) {
        return error.what();
    }
    return "";
}

}  // namespace

TEST_CASE("isolation settings: isolated, robot and the isolation table are the host's and the component never sees them") {
    const InstanceConfig config = split(R"(
isolated = true
robot = "r2"
tick_ms = 5
greeting = "hi"

[isolation]
watchdog_ms = 200
memory_limit_mb = 256
restart_limit = 2
restart_delay_ms = 10
restart_delay_max_ms = 40
stable_after_ms = 3000
save_state_ms = 100
)");
    CHECK(config.isolated);
    CHECK(config.robot == "r2");
    CHECK(config.component.section() == "crasher");
    CHECK(config.component.table().size() == 2);
    CHECK(config.component.table().contains("tick_ms"));
    CHECK(config.component.table().contains("greeting"));
    CHECK_FALSE(config.component.table().contains("isolated"));
    CHECK_FALSE(config.component.table().contains("isolation"));
    CHECK_FALSE(config.component.table().contains("robot"));
    CHECK(config.isolation.watchdog == 200ms);
    CHECK(config.isolation.memory_limit_mb == 256);
    CHECK(config.isolation.save_state_every == 100ms);
    CHECK(config.isolation.restart.limit == 2);
    CHECK(config.isolation.restart.delay == 10ms);
    CHECK(config.isolation.restart.delay_max == 40ms);
    CHECK(config.isolation.restart.stable_after == 3000ms);
    // What the component reads is checked for typos as before: nothing of the host's is left to trip it.
    CHECK(config.component.unknown_keys().size() == 2);
}

TEST_CASE("isolation settings: the defaults") {
    const InstanceConfig config = split("tick_ms = 5");
    CHECK_FALSE(config.isolated);
    CHECK(config.component.table().contains("tick_ms"));
    CHECK(config.isolation.watchdog == 1000ms);
    CHECK(config.isolation.memory_limit_mb == 0);
    CHECK(config.isolation.save_state_every == 1000ms);
    CHECK(config.isolation.restart.limit == 5);
    CHECK(config.isolation.restart.delay == 50ms);
    CHECK(config.isolation.restart.delay_max == 5000ms);
    CHECK(config.isolation.restart.stable_after == 10000ms);

    const InstanceConfig off = split("isolated = false\n[isolation]\nwatchdog_ms = 0\nsave_state_ms = 0");
    CHECK_FALSE(off.isolated);
    CHECK(off.isolation.watchdog == 0ms);  // 0: no watchdog
    CHECK(off.isolation.save_state_every == 0ms);
    CHECK(off.component.table().empty());

    CHECK(split("").component.table().empty());
}

TEST_CASE("isolation settings: a watchdog shorter than 20 ms is refused with the fix") {
    const std::string why = refusal("[isolation]\nwatchdog_ms = 5");
    CHECK_THAT(why, Contains("[crasher.isolation]") && Contains("watchdog_ms = 5") &&
                        Contains("use 0 (no watchdog) or at least 20"));
    CHECK(refusal("[isolation]\nwatchdog_ms = 20").empty());
    CHECK_THAT(refusal("[isolation]\nwatchdog_ms = -1"), Contains("watchdog_ms = -1") && Contains("at least 0"));
}

TEST_CASE("isolation settings: a memory limit too small to start a child host is refused with the fix") {
    const std::string why = refusal("[isolation]\nmemory_limit_mb = 10");
    CHECK_THAT(why, Contains("[crasher.isolation]") && Contains("memory_limit_mb = 10") &&
                        Contains("use 0 (no limit) or at least 64"));
    CHECK(refusal("[isolation]\nmemory_limit_mb = 64").empty());
}

TEST_CASE("isolation settings: restart_delay_max_ms below restart_delay_ms is refused with the fix") {
    const std::string why = refusal("[isolation]\nrestart_delay_ms = 100\nrestart_delay_max_ms = 50");
    CHECK_THAT(why, Contains("restart_delay_max_ms (50)") && Contains("below restart_delay_ms (100)") &&
                        Contains("raise it or lower restart_delay_ms"));
    // Below the default delay (50) too, when only the maximum is given.
    CHECK_THAT(refusal("[isolation]\nrestart_delay_max_ms = 10"), Contains("restart_delay_max_ms (10)"));
    CHECK_THAT(refusal("[isolation]\nrestart_limit = -1"), Contains("restart_limit = -1") && Contains("at least 0"));
}

TEST_CASE("isolation settings: a typo in the isolation table is refused with did you mean") {
    const std::string why = refusal("[isolation]\nwatchdog_sm = 200");
    CHECK_THAT(why, Contains("[crasher.isolation]") && Contains("unknown key 'watchdog_sm'") &&
                        Contains("did you mean watchdog_ms?") && Contains("fix the key"));
    CHECK_THAT(why, Contains("restart_limit"));  // the keys it reads are listed
}

TEST_CASE("isolation settings: isolated must be a boolean and isolation a table") {
    CHECK_THAT(refusal("isolated = \"yes\""),
               Contains("[crasher]") && Contains("isolated must be true or false") && Contains("isolated = true"));
    CHECK_THAT(refusal("isolated = 1"), Contains("isolated must be true or false"));
    CHECK_THAT(refusal("isolation = 5"), Contains("isolation must be a table") && Contains("[crasher.isolation]"));
    CHECK_THAT(refusal("[isolation]\nwatchdog_ms = \"fast\""),
               Contains("watchdog_ms") && Contains("expected") && Contains("string"));
}
