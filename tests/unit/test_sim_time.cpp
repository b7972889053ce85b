// Sim time in a host: the SimClock follows DIDDY_CLOCK (and refuses what cannot be true),
// and a component's timers tick in simulated time, deterministically.

#include "bus_probe.hpp"
#include "component_host.hpp"
#include "sim_clock.hpp"

#include <diddy/channels.hpp>
#include <diddy/engine_power_t.hpp>
#include <diddy/sim_clock_t.hpp>

#include <catch2/catch.hpp>

#include <condition_variable>
#include <mutex>
#include <thread>

using namespace diddy::host;
using diddy::runtime::Bus;
using diddy::test::ScratchDirectory;
using diddy::test::test_component;

namespace {

struct SimFixture {
    ScratchDirectory scratch;
    Bus bus{"memq://"};
    std::unique_ptr<SimClock> clock;
    std::unique_ptr<ComponentHost> host;
    std::mutex mutex;
    std::condition_variable arrived;
    std::vector<diddy::engine_power_t> ticks;

    SimFixture() {
        // Silence by the wall clock is FollowedSimulator's (its own tests): none here, however slow the machine.
        clock = std::make_unique<SimClock>(bus, diddy::runtime::TimeFollowerSettings{},
                                           FollowedSimulatorSettings{std::chrono::hours(1)});
        ComponentHostSettings settings;
        settings.private_directory = scratch.path();
        settings.directories = ComponentDirectories({TEST_COMPONENT_DIR});
        settings.config_for = [](const std::string& name) { return diddy::Config(name, toml::parse("tick_ms = 250")); };
        host = std::make_unique<ComponentHost>(bus, *clock, clock.get(), settings,
                                               [](const std::string&, uint64_t, const std::string&) {});
        bus.subscribe<diddy::engine_power_t>("TEST_TICK", [this](const diddy::engine_power_t& tick) {
            std::lock_guard lock(mutex);
            ticks.push_back(tick);
            arrived.notify_all();
        });
        bus.start();
    }
    ~SimFixture() {
        host.reset();
        bus.stop();
    }

    void tick(int64_t utime, const std::string& sender = "simulator (pid 1 on box)") {
        diddy::sim_clock_t message{};
        message.utime = utime;
        message.sender = sender;
        bus.publish(diddy::channel::clock, message);
    }
    // The clock believes its first time once three ticks agree: these end at utime.
    void start_clock_at(int64_t utime) {
        tick(utime - 20'000);
        tick(utime - 10'000);
        tick(utime);
        wait_for_clock(utime);
    }
    // Until the clock shows utime (the bus thread has handled the tick); the 10 s only bound a hang.
    void wait_for_clock(int64_t utime) {
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
        while (clock->now_utime() != utime && std::chrono::steady_clock::now() < deadline) {
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
        REQUIRE(clock->now_utime() == utime);
    }
};

}  // namespace

TEST_CASE_METHOD(SimFixture, "a component's 250 ms timer fires every 25 steps of 10 ms of sim time, at those times") {
    start_clock_at(1'000'000);
    REQUIRE(host->install("", test_component("echo_v1")).ok);
    // Paced as lockstep paces it: the next step only once the component has answered this one
    // (a ping answered on its thread, after any timer of this step).
    diddy::test::EchoProbe probe(bus);
    for (int64_t step = 1; step <= 100; ++step) {
        tick(1'000'000 + step * 10'000);
        REQUIRE(probe.ping());
    }
    wait_for_clock(2'000'000);
    std::unique_lock lock(mutex);
    REQUIRE(arrived.wait_for(lock, std::chrono::seconds(2), [&] { return ticks.size() >= 4; }));
    lock.unlock();
    std::this_thread::sleep_for(std::chrono::milliseconds(100));  // and no more than those
    lock.lock();
    REQUIRE(ticks.size() == 4);
    for (std::size_t i = 0; i < ticks.size(); ++i) {
        CHECK(ticks[i].utime == 1'000'000 + static_cast<int64_t>(i + 1) * 250'000);
        CHECK(ticks[i].right == static_cast<int16_t>(i + 1));
    }
}

TEST_CASE_METHOD(SimFixture, "no timer fires while sim time stands still, however long the wall clock runs") {
    start_clock_at(1'000'000);
    REQUIRE(host->install("", test_component("echo_v1")).ok);
    std::this_thread::sleep_for(std::chrono::milliseconds(600));
    std::lock_guard lock(mutex);
    CHECK(ticks.empty());
}

TEST_CASE_METHOD(SimFixture, "a forged tick of 2^63-1 is refused and counted, and sim time goes on") {
    start_clock_at(1'000'000);
    tick(INT64_MAX);
    tick(1'010'000);
    wait_for_clock(1'010'000);
    const auto refused = bus.refusals().snapshot();
    REQUIRE(refused.size() == 1);
    CHECK(refused.front().channel == diddy::channel::clock);
    CHECK(refused.front().implausible == 1);
    CHECK_THAT(refused.front().last, Catch::Contains("beyond any clock"));
}

TEST_CASE_METHOD(SimFixture, "a timer follows sim time back when a simulator starts anew") {
    start_clock_at(5'000'000);
    REQUIRE(host->install("", test_component("echo_v1")).ok);
    diddy::test::EchoProbe probe(bus);
    // A new simulator from 1 s: the clock follows after 100 ticks that agree, then the timer.
    for (int64_t step = 0; step <= 150; ++step) {
        tick(1'000'000 + step * 10'000);
        REQUIRE(probe.ping());
    }
    wait_for_clock(2'500'000);
    std::lock_guard lock(mutex);
    REQUIRE_FALSE(ticks.empty());
    CHECK(ticks.back().utime < 2'600'000);  // ticking in the new run's time
    CHECK(ticks.back().utime > 2'000'000);
}

TEST_CASE_METHOD(SimFixture, "a host started beside two interleaved clocks follows the first it hears, and says so") {
    // A host started on a bus where another host's simulator already ticks, just as its own
    // starts: the two clocks come strictly in turn, 1 s apart. Three ticks in a row of one
    // clock must agree before the first time is believed; mixed, they never did, so the host
    // had no time at all and named no second simulator.
    for (int64_t step = 0; step < 10; ++step) {
        tick(2'000'000 + step * 10'000, "simulator (pid 2 on box)");
        tick(1'000'000 + step * 10'000);
    }
    wait_for_clock(2'090'000);
    CHECK_THAT(clock->problem(), Catch::Contains("this host follows simulator (pid 2 on box) (heard first) and "
                                                 "ignores simulator (pid 1 on box)"));
}

TEST_CASE_METHOD(SimFixture, "with two simulators on the bus the clock follows the first, and says so with the fix") {
    start_clock_at(1'000'000);
    // A second simulation, 2 s ahead, interleaved with the first: its ticks would pull the time
    // forward (the first's would then be late); they are ignored.
    for (int64_t step = 1; step <= 10; ++step) {
        tick(3'000'000 + step * 10'000, "simulator (pid 2 on box)");
        tick(1'000'000 + step * 10'000);
    }
    wait_for_clock(1'100'000);
    const std::string problem = clock->problem();
    CHECK_THAT(problem, Catch::Contains("two simulators publish DIDDY_CLOCK on memq://: this host follows simulator "
                                        "(pid 1 on box) (heard first) and ignores simulator (pid 2 on box)"));
    CHECK_THAT(problem, Catch::Contains("scripts/run-simulation.sh --name two --bus 7668 --panel-port 8081"));
    const auto refused = bus.refusals().snapshot();
    REQUIRE(refused.size() == 1);
    CHECK(refused.front().implausible == 10);
    CHECK_THAT(refused.front().last, Catch::Contains("a tick of simulator (pid 2 on box), not of simulator (pid 1 on box)"));
}
