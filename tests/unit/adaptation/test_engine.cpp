// The whole logic on a simulated clock: a silent sensor switches the mode 300 ms after its
// last sample, at the same step every run; a FAILED instance is restarted at most 3 times a
// minute, each instance on its own; the adaptation never matches itself.

#include "adaptation_engine.hpp"

#include "config_text.hpp"

#include <diddy/component_status_t.hpp>

#include "states.hpp"

#include <catch2/catch.hpp>

using namespace diddy::adaptation;
using diddy::component_status_t;

namespace {

constexpr int64_t kMs = 1000;

struct Run {
    explicit Run(const std::string& text) : engine(test::settings_from(text), "adaptation", 0, outputs()) {}
    Outputs outputs() {
        Outputs out;
        out.request = [this](const std::string& host, const std::string& verb, const std::string& component,
                             const std::string&) {
            requests.push_back(verb + " " + component + "@" + host);
            return static_cast<int64_t>(requests.size());
        };
        out.event = [this](const Event& event) { events.push_back(event); };
        return out;
    }
    void status(const std::map<std::string, int8_t>& states, int64_t now) {
        std::map<std::string, InstanceState> instances;
        for (const auto& [name, state] : states) instances[name] = {state, 0, state == state::failed ? "boom" : ""};
        instances["adaptation"] = {state::active, 0, ""};
        engine.host_status("sim", true, instances, now, 0);
    }
    void reply_all(bool ok) {
        while (replied < requests.size()) engine.on_reply(static_cast<int64_t>(++replied), "sim", ok, "ok", 0);
    }
    AdaptationEngine engine;
    std::vector<std::string> requests;
    std::vector<Event> events;
    std::size_t replied = 0;
};

const std::string kFallback = R"(
initial_mode = "normal"
[modes]
normal = ["magnetometer", "pathfinder"]
degraded = ["mag_b", "pathfinder"]
[[rule]]
name = "compass-fallback"
when = "DIDDY_RAW_MAG[sim_mag] silent 300 ms"
do = "mode degraded"
)";

// Sensor A every 10 ms until 20 s, B throughout; the check every 10 ms; the fallback's fire time.
std::vector<std::pair<int64_t, std::string>> fallback_run() {
    Run run(kFallback);
    run.status({{"magnetometer", state::active}, {"mag_b", state::resolved},
                {"pathfinder", state::active}},
               0);
    run.engine.start(0);
    for (int64_t now = 10 * kMs; now <= 21'000 * kMs; now += 10 * kMs) {
        if (now <= 20'000 * kMs) run.engine.observe("DIDDY_RAW_MAG", {now, "sim_mag", {}}, now, now, 0);
        run.engine.observe("DIDDY_RAW_MAG", {now, "sim_mag_b", {}}, now, now, 0);
        run.engine.tick(now, 0);
        run.reply_all(true);
    }
    std::vector<std::pair<int64_t, std::string>> decisions;
    for (const auto& event : run.events) decisions.emplace_back(event.utime, event.action);
    CHECK(run.requests == std::vector<std::string>{"stop magnetometer@sim", "start mag_b@sim"});
    CHECK(run.engine.mode() == "degraded");
    return decisions;
}

}  // namespace

TEST_CASE("engine: the fallback fires 300 ms after sensor A's last sample, the same in every run", "[engine]") {
    const auto first = fallback_run();
    REQUIRE(first.size() == 4);
    CHECK(first[0] == std::make_pair(int64_t{0}, std::string("mode normal")));  // already so: nothing sent
    CHECK(first[1] == std::make_pair(20'300 * kMs, std::string("mode degraded: stop magnetometer@sim")));
    CHECK(first[3] == std::make_pair(20'300 * kMs, std::string("mode degraded")));
    CHECK(fallback_run() == first);
}

TEST_CASE("engine: restart what failed, at most 3 times a minute per instance, never itself", "[engine]") {
    Run run(R"(
[[rule]]
name = "restart-failed"
when = "* is FAILED"
cooldown_ms = 1000
max_fires = 3
per_s = 60
do = "start {instance}@{host}"
)");
    // The robot fails again one second after every restart, for a minute; the mag fails once.
    int64_t now = 0;
    run.status({{"robot", state::failed}, {"mag", state::failed}}, now);
    for (int second = 1; second < 60; ++second) {
        now = second * 1000 * kMs;
        run.engine.tick(now, 0);
        run.reply_all(true);
        run.status({{"robot", second % 2 ? state::active : state::failed},
                    {"mag", state::active}},
                   now + 1);
    }
    const auto robot_starts = std::count(run.requests.begin(), run.requests.end(), "start robot@sim");
    const auto mag_starts = std::count(run.requests.begin(), run.requests.end(), "start mag@sim");
    CHECK(robot_starts == 3);
    CHECK(mag_starts == 1);
    CHECK(std::count(run.requests.begin(), run.requests.end(), "start adaptation@sim") == 0);
    const auto limit = std::find_if(run.events.begin(), run.events.end(),
                                    [](const Event& event) { return event.message.find("limit reached") == 0; });
    REQUIRE(limit != run.events.end());
    CHECK(limit->rule == "restart-failed {robot@sim}");
    CHECK(limit->observed == "robot@sim is FAILED (boom)");
    const auto statuses = run.engine.rule_statuses(now);
    const auto robot = std::find_if(statuses.begin(), statuses.end(),
                                    [](const RuleStatus& s) { return s.rule == "restart-failed {robot@sim}"; });
    REQUIRE(robot != statuses.end());
    CHECK(robot->state == "limited");
    CHECK(robot->fired == 3);
}

TEST_CASE("engine: a low battery limits the power, and the clear threshold lifts it", "[engine]") {
    Run run(R"(
[[rule]]
name = "low-battery"
when = "DIDDY_BATTERY.volts < 10.8"
for_ms = 2000
clear_when = "DIDDY_BATTERY.volts > 11.2"
do = ["limit_power 50", "stop command_log"]
on_clear = ["limit_power 100", "start command_log"]
)");
    std::vector<double> limits;
    run.status({{"command_log", state::active}}, 0);
    // 12 V falling 0.1 V a second to 10 V, then rising 0.1 V a second.
    for (int second = 0; second <= 60; ++second) {
        const double volts = second <= 20 ? 12.0 - 0.1 * second : 10.0 + 0.1 * (second - 20);
        const int64_t now = second * 1000 * kMs;
        run.engine.observe("DIDDY_BATTERY", {now, "sim", {{"volts", volts}}}, now, now, 0);
        run.engine.tick(now, 0);
        run.reply_all(true);
    }
    std::vector<std::pair<int64_t, std::string>> decisions;
    for (const auto& event : run.events) decisions.emplace_back(event.utime / kMs / 1000, event.action);
    REQUIRE_FALSE(run.events.empty());
    CHECK_THAT(run.events[0].observed, Catch::Matchers::EndsWith("(< 10.8) (held 2000 ms)"));
    // Below 10.8 V from 13 s (10.7 V), held 2 s: 15 s. Above 11.2 V from 33 s (11.3 V): cleared there.
    CHECK(decisions == std::vector<std::pair<int64_t, std::string>>{{15, "limit_power 50"},
                                                                    {15, "stop command_log@sim"},
                                                                    {33, "limit_power 100"},
                                                                    {33, "start command_log@sim"}});
}

TEST_CASE("engine: names a host does not have are found at its report, unreported hosts after the wait",
          "[engine]") {
    Run run(R"(
host_wait_ms = 1000
initial_mode = "normal"
[modes]
normal = ["magnetometer", "robot@elsewhere"]
degraded = ["mag_c"]
[[rule]]
name = "spare"
when = "DIDDY_BATTERY.volts < 10"
do = ["install mag_d=/x/magnetometer.so", "start mag_d", "stop mag_e"]
)");
    CHECK(run.engine.unknown_instances("sim").empty());  // not reported yet: nothing to judge
    run.status({{"magnetometer", state::active}}, 0);
    const std::string unknown = run.engine.unknown_instances("sim");
    CHECK_THAT(unknown, Catch::Matchers::Contains("mode 'degraded' names 'mag_c', which host 'sim' does not have (it "
                                                  "has: adaptation, magnetometer)"));
    CHECK_THAT(unknown, Catch::Matchers::Contains("rule 'spare' names 'mag_e'"));
    CHECK(unknown.find("mag_d") == std::string::npos);  // its install action makes it
    CHECK(run.engine.unreported_hosts(999).empty());
    CHECK_THAT(run.engine.unreported_hosts(1000),
               Catch::Matchers::Contains("mode 'normal' names host 'elsewhere', which has not reported"));
}

TEST_CASE("engine: the adaptation itself named with its own host is refused at that host's report", "[engine]") {
    Run run(R"(
[[rule]]
name = "oops"
when = "DIDDY_BATTERY.volts < 10"
do = "stop adaptation@sim"
)");
    run.status({}, 0);
    CHECK_THAT(run.engine.unknown_instances("sim"),
               Catch::Matchers::Contains("rule 'oops' names adaptation@sim, the adaptation component itself"));
}

TEST_CASE("engine: with no rules it sends nothing and decides nothing, whatever it hears", "[engine]") {
    Run run("");
    run.status({{"robot", state::failed}}, 0);
    run.engine.start(0);
    for (int64_t now = 10 * kMs; now <= 1'000 * kMs; now += 10 * kMs) {
        run.engine.observe("DIDDY_BATTERY", {now, "", {}}, now, now, 0);
        run.engine.tick(now, 0);
        run.engine.poll(now);
    }
    CHECK(run.requests.empty());
    CHECK(run.events.empty());
    CHECK(run.engine.rule_statuses(1'000 * kMs).empty());
    CHECK(run.engine.mode().empty());
    CHECK_FALSE(run.engine.busy());
}
