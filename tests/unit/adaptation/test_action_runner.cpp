// Carrying out: one request at a time, each awaited; a failed start rolls the switch back;
// a request without a reply times out; a dry run sends nothing.

#include "action_runner.hpp"

#include "config_text.hpp"
#include "rule_text.hpp"

#include <diddy/component_status_t.hpp>

#include "states.hpp"

#include <catch2/catch.hpp>

using namespace diddy::adaptation;
using diddy::component_status_t;
using Catch::Matchers::Contains;

namespace {

struct Sent {
    int64_t id;
    std::string host, verb, component, path;
};

struct Harness {
    explicit Harness(const std::string& extra = "")
        : settings(test::settings_from(extra + R"(
initial_mode = "normal"
[modes]
normal = ["magnetometer", "pathfinder"]
degraded = ["mag_b", "pathfinder"]
)")),
          world(0),
          runner(settings, world, outputs()) {
        world.set_own_host("sim");
        world.host_status("sim",
                          {{"magnetometer", {state::active, 0, ""}},
                           {"mag_b", {state::resolved, 0, ""}},
                           {"pathfinder", {state::active, 0, ""}}},
                          0);
    }
    Outputs outputs() {
        Outputs out;
        out.request = [this](const std::string& host, const std::string& verb, const std::string& component,
                             const std::string& path) {
            sent.push_back({next_id, host, verb, component, path});
            return next_id++;
        };
        out.limit_power = [this](double percent, const std::string&) { limits.push_back(percent); };
        out.cancel_route = [this] { ++cancels; };
        out.event = [this](const Event& event) { events.push_back(event); };
        return out;
    }
    Job job(const std::vector<std::string>& actions) {
        Job job{"r", "seen", 42, {}, {}};
        for (const auto& text : actions) job.actions.push_back(parse_action(text));
        return job;
    }
    void reply(bool ok, const std::string& message = "done") {
        REQUIRE_FALSE(sent.empty());
        CHECK(runner.on_reply(sent.back().id, sent.back().host, ok, message, 0));
    }

    AdaptationSettings settings;
    World world;
    ActionRunner runner;
    std::vector<Sent> sent;
    std::vector<Event> events;
    std::vector<double> limits;
    int cancels = 0;
    int64_t next_id = 100;
};

}  // namespace

TEST_CASE("action runner: a mode switch, one awaited request at a time", "[runner]") {
    Harness h;
    h.runner.enqueue(h.job({"mode degraded", "log switched"}), 0);
    REQUIRE(h.sent.size() == 1);  // the start waits for the stop's reply
    CHECK(h.sent[0].verb == "stop");
    CHECK(h.sent[0].component == "magnetometer");
    CHECK(h.sent[0].host == "sim");
    CHECK_FALSE(h.runner.on_reply(999, "sim", true, "not ours", 0));
    CHECK_FALSE(h.runner.on_reply(h.sent[0].id, "elsewhere", true, "another host's", 0));
    h.reply(true, "magnetometer: ACTIVE -> RESOLVED");
    REQUIRE(h.sent.size() == 2);
    CHECK(h.sent[1].verb == "start");
    CHECK(h.sent[1].component == "mag_b");
    h.reply(true);
    CHECK(h.runner.mode() == "degraded");
    CHECK_FALSE(h.runner.busy());
    REQUIRE(h.events.size() == 4);
    CHECK(h.events[0].action == "mode degraded: stop magnetometer@sim");
    CHECK(h.events[0].message == "magnetometer: ACTIVE -> RESOLVED");
    CHECK(h.events[0].utime == 42);
    CHECK(h.events[2].action == "mode degraded");
    CHECK(h.events[2].message == "now in mode degraded");
    CHECK(h.events[3].action == "log switched");
}

TEST_CASE("action runner: a start that fails rolls the switch back", "[runner]") {
    Harness h;
    h.runner.enqueue(h.job({"mode degraded"}), 0);
    h.reply(true);   // stop magnetometer
    h.reply(false, "mag_b: on_start failed: no such device");
    REQUIRE(h.sent.size() == 3);
    CHECK(h.sent[2].verb == "start");  // magnetometer again
    CHECK(h.sent[2].component == "magnetometer");
    h.reply(true);
    CHECK(h.runner.mode().empty());
    const Event& last = h.events.back();
    CHECK(last.action == "mode degraded");
    CHECK_FALSE(last.ok);
    CHECK_THAT(last.message, Contains("rolled back after: start mag_b@sim: mag_b: on_start failed: no such device"));
}

TEST_CASE("action runner: a request without a reply times out and the next step goes on", "[runner]") {
    Harness h("request_timeout_ms = 500\n");
    h.runner.enqueue(h.job({"start mag_b", "limit_power 40", "cancel_route"}), 0);
    REQUIRE(h.sent.size() == 1);
    h.runner.poll(499'000);
    CHECK(h.limits.empty());
    h.runner.poll(500'000);
    REQUIRE(h.events.size() == 3);
    CHECK_FALSE(h.events[0].ok);
    CHECK_THAT(h.events[0].message, Contains("no reply from host sim within 500 ms"));
    CHECK(h.limits == std::vector<double>{40.0});
    CHECK(h.cancels == 1);
}

TEST_CASE("action runner: a dry run reports every step and sends nothing", "[runner]") {
    Harness h("dry_run = true\n");
    h.runner.enqueue(h.job({"mode degraded", "stop pathfinder", "limit_power 10", "cancel_route"}), 0);
    CHECK(h.sent.empty());
    CHECK(h.limits.empty());
    CHECK(h.cancels == 0);
    REQUIRE(h.events.size() == 6);
    for (const auto& event : h.events) {
        if (event.action != "mode degraded") CHECK(event.message == "dry run: not sent");
    }
    CHECK(h.events[0].action == "mode degraded: stop magnetometer@sim");
}

TEST_CASE("action runner: {instance} and {host} name what the \"*\" matched", "[runner]") {
    Harness h;
    Job job = h.job({"start {instance}@{host}"});
    job.binding.instance = {"robot", "other"};
    h.runner.enqueue(job, 0);
    REQUIRE(h.sent.size() == 1);
    CHECK(h.sent[0].component == "robot");
    CHECK(h.sent[0].host == "other");
}

TEST_CASE("action runner: waits for its own host before it names it", "[runner]") {
    const AdaptationSettings settings = test::settings_from("initial_mode = \"normal\"\n[modes]\nnormal = [\"robot\"]\n");
    World world(0);
    std::vector<std::string> hosts;
    Outputs out;
    out.request = [&](const std::string& host, const std::string&, const std::string&, const std::string&) {
        hosts.push_back(host);
        return int64_t{1};
    };
    ActionRunner runner(settings, world, out);
    Job job{"r", "", 0, {parse_action("start robot")}, {}};
    runner.enqueue(job, 0);
    CHECK(hosts.empty());
    world.set_own_host("sim");
    runner.poll(0);
    CHECK(hosts == std::vector<std::string>{"sim"});
}
