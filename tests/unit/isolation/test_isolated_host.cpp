// ComponentHost with isolated instances, for real: diddy-child-host processes running the
// test components (crasher, echo) on a UDP multicast bus, crashed every way the crasher
// knows, restarted by the host's own schedule. Runs in a network namespace of its own
// (tests/e2e/in_private_network.sh), as ctest starts it.
//
// ComponentHost is not thread-safe: as in HostService, every call to it runs on one control
// thread (an Executor), failures are handed to that thread, and restarts are scheduled on it
// with Executor::after(). The test thread posts and waits.

#include "bus_probe.hpp"
#include "component_host.hpp"
#include "executor.hpp"
#include "wall_clock.hpp"

#include <catch2/catch.hpp>

#include <diddy/command_t.hpp>
#include <diddy/engine_power_t.hpp>

#include <cerrno>
#include <csignal>
#include <condition_variable>
#include <fstream>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <sys/resource.h>
#include <thread>
#include <unistd.h>
#include <vector>

using namespace diddy::host;
using namespace std::chrono_literals;
using Catch::Contains;
using diddy::Result;
using diddy::runtime::Bus;
using diddy::runtime::WallClock;
using diddy::test::EchoProbe;
using diddy::test::ScratchDirectory;
using diddy::test::test_component;
using SteadyClock = std::chrono::steady_clock;

namespace {

// Inside the test's own network namespace: nobody else is on it.
constexpr const char* kBusUrl = "udpm://239.255.76.67:7801?ttl=0";

bool process_exists(int pid) { return pid > 0 && (::kill(pid, 0) == 0 || errno != ESRCH); }

// Waits up to `timeout` for the process to be gone (ESRCH); the timeout only bounds a hang.
bool process_gone(int pid, std::chrono::milliseconds timeout = 10000ms) {
    const auto deadline = SteadyClock::now() + timeout;
    while (process_exists(pid)) {
        if (SteadyClock::now() > deadline) return false;
        std::this_thread::sleep_for(5ms);
    }
    return true;
}

int parent_of(int pid) {
    std::ifstream status("/proc/" + std::to_string(pid) + "/status");
    std::string line;
    while (std::getline(status, line)) {
        if (line.rfind("PPid:", 0) == 0) return std::stoi(line.substr(5));
    }
    return -1;
}

long milliseconds(SteadyClock::duration duration) {
    return static_cast<long>(std::chrono::duration_cast<std::chrono::milliseconds>(duration).count());
}

// The crasher's ticks on TEST_CRASH_ALIVE: utime = the commands it has heard, left = its pid's
// low 15 bits; and what it says on TEST_CRASH_SAVED (each save) and TEST_CRASH_HANGING (its
// thread is stuck from then on): x = the count. The default timeouts only bound a hang.
class AliveProbe {
public:
    explicit AliveProbe(Bus& bus) : bus_(bus) {
        subscription_ = bus_.subscribe<diddy::engine_power_t>("TEST_CRASH_ALIVE", [this](const diddy::engine_power_t& alive) {
            std::lock_guard lock(mutex_);
            latest_[alive.left] = alive.utime;
            ++arrivals_[alive.left];
            arrived_.notify_all();
        });
        saved_subscription_ = bus_.subscribe<diddy::command_t>("TEST_CRASH_SAVED", [this](const diddy::command_t& saved) {
            std::lock_guard lock(mutex_);
            last_saved_ = static_cast<int64_t>(saved.x);
            arrived_.notify_all();
        });
        hanging_subscription_ = bus_.subscribe<diddy::command_t>("TEST_CRASH_HANGING", [this](const diddy::command_t&) {
            std::lock_guard lock(mutex_);
            ++hangs_;
            arrived_.notify_all();
        });
    }
    ~AliveProbe() {
        bus_.unsubscribe(subscription_);
        bus_.unsubscribe(saved_subscription_);
        bus_.unsubscribe(hanging_subscription_);
    }

    // The count of the next tick of the crasher in process `pid` after this call, or nullopt after timeout.
    std::optional<int64_t> next_count(int pid, std::chrono::milliseconds timeout = 10000ms) {
        const auto key = static_cast<int16_t>(pid & 0x7fff);
        std::unique_lock lock(mutex_);
        const uint64_t seen = arrivals_[key];
        if (!arrived_.wait_for(lock, timeout, [&] { return arrivals_[key] > seen; })) return std::nullopt;
        return latest_[key];
    }
    // Waits until the crasher in `pid` reports `count` heard; the last count seen.
    std::optional<int64_t> wait_for_count(int pid, int64_t count, std::chrono::milliseconds timeout = 10000ms) {
        const auto deadline = SteadyClock::now() + timeout;
        std::optional<int64_t> last;
        while (SteadyClock::now() < deadline) {
            last = next_count(pid, 500ms);
            if (last && *last == count) break;
        }
        return last;
    }
    // Waits until the crasher's latest save is of `count`: the host has it before the crasher
    // runs anything it is asked after this (see crash_component.cpp).
    bool wait_for_saved(int64_t count, std::chrono::milliseconds timeout = 10000ms) {
        std::unique_lock lock(mutex_);
        return arrived_.wait_for(lock, timeout, [&] { return last_saved_ == count; });
    }
    // Waits until crasher handlers (x = 3) have announced `count` hangs in this probe's life.
    bool wait_for_hangs(uint64_t count, std::chrono::milliseconds timeout = 10000ms) {
        std::unique_lock lock(mutex_);
        return arrived_.wait_for(lock, timeout, [&] { return hangs_ >= count; });
    }

private:
    Bus& bus_;
    Bus::SubscriptionId subscription_;
    Bus::SubscriptionId saved_subscription_;
    Bus::SubscriptionId hanging_subscription_;
    std::mutex mutex_;
    std::condition_variable arrived_;
    std::map<int16_t, int64_t> latest_;
    std::map<int16_t, uint64_t> arrivals_;
    std::optional<int64_t> last_saved_;
    uint64_t hangs_ = 0;
};

struct Snapshot {
    ComponentStatus status;
    SteadyClock::time_point at;
};

struct Found {
    std::size_t index;  // in the history: wait for what comes after it
    Snapshot snapshot;
    const ComponentStatus& status() const { return snapshot.status; }
};

// A ComponentHost with isolated instances on a UDP multicast bus, driven from a control
// thread of its own as HostService drives it.
struct IsolationFixture {
    ScratchDirectory scratch;
    Bus bus{kBusUrl};
    WallClock clock;
    Executor control;
    std::unique_ptr<ComponentHost> host;  // touched on the control thread only
    std::unique_ptr<AliveProbe> alive;

    std::mutex mutex;  // guards what follows
    std::condition_variable changed;
    std::map<std::string, std::string> config_text;  // instance name -> TOML of its section
    std::vector<Snapshot> history;                   // every status of every component, at every change
    std::vector<std::string> control_errors;         // what control steps threw

    explicit IsolationFixture(std::filesystem::path child_program = CHILD_HOST_PROGRAM) {
        // A segfaulting child must not leave a core file behind (core_pattern may be plain "core").
        const rlimit no_core{0, 0};
        ::setrlimit(RLIMIT_CORE, &no_core);

        ComponentHostSettings settings;
        settings.host_name = "isolation-test";
        settings.private_directory = scratch.path() / "private";
        settings.instance.hook_timeout = 2000ms;
        settings.directories = ComponentDirectories({TEST_COMPONENT_DIR});
        settings.config_for = [this](const std::string& name) {
            std::lock_guard lock(mutex);
            return diddy::Config(name, toml::parse(config_text[name]));
        };
        // As HostService sets them up.
        settings.child_launch.program = std::move(child_program);
        settings.child_launch.host_name = settings.host_name;
        settings.child_launch.lcm_url = bus.url();
        settings.child_launch.private_directory = settings.private_directory;
        settings.child_launch.instance = settings.instance;
        settings.schedule = [this](std::chrono::milliseconds delay, std::function<void()> task) {
            control.after(delay, [this, task = std::move(task)] {
                if (host) task();
            });
        };

        // Catch's assertions belong to the test thread: the control thread only counts.
        control.set_error_handler([this](const std::string& what) {
            std::lock_guard lock(mutex);
            control_errors.push_back(what);
        });
        control.start();
        bus.start();
        alive = std::make_unique<AliveProbe>(bus);
        on_control([this, settings] {
            host = std::make_unique<ComponentHost>(
                bus, clock, nullptr, settings,
                [this](const std::string& name, uint64_t load, const std::string& why) {
                    control.post([this, name, load, why] {
                        if (host) host->fail(name, load, why);
                    });
                },
                [this](const std::string& name, uint64_t load, const std::string& problem) {
                    control.post([this, name, load, problem] {
                        if (host) host->note_problem(name, load, problem);
                    });
                });
            host->on_change([this] {
                if (!host) return;  // being destroyed
                const auto now = SteadyClock::now();
                const auto statuses = host->status();
                std::lock_guard lock(mutex);
                for (const auto& status : statuses) history.push_back({status, now});
                changed.notify_all();
            });
        });
    }

    ~IsolationFixture() {
        try {
            on_control([this] { host.reset(); });
        } catch (const std::exception& error) {
            FAIL_CHECK(error.what());
        }
        control.stop();
        alive.reset();
        bus.stop();
        std::lock_guard lock(mutex);
        for (const auto& what : control_errors) FAIL_CHECK("a control step threw: " << what);
    }

    // Runs `task` on the control thread and returns what it returns.
    template <class Task>
    auto on_control(Task task) -> std::invoke_result_t<Task&> {
        using Value = std::invoke_result_t<Task&>;
        auto packaged = std::make_shared<std::packaged_task<Value()>>(std::move(task));
        auto future = packaged->get_future();
        control.post([packaged] { (*packaged)(); });
        if (future.wait_for(30s) != std::future_status::ready) {
            throw std::runtime_error("the control thread did not run a step within 30 s");
        }
        return future.get();
    }

    void configure(const std::string& name, const std::string& toml_text) {
        std::lock_guard lock(mutex);
        config_text[name] = toml_text;
    }

    Result install(const std::string& name, const std::filesystem::path& path, bool start = true, bool isolated = true) {
        return on_control([=, this] { return host->install(name, path, start, isolated); });
    }
    Result start(const std::string& name) {
        return on_control([=, this] { return host->start(name); });
    }
    Result stop(const std::string& name) {
        return on_control([=, this] { return host->stop(name); });
    }
    Result reload(const std::string& name) {
        return on_control([=, this] { return host->reload(name); });
    }
    Result isolate(const std::string& name) {
        return on_control([=, this] { return host->isolate(name); });
    }
    Result uninstall(const std::string& name) {
        return on_control([=, this] { return host->uninstall(name); });
    }
    bool has(const std::string& name) {
        return on_control([=, this] { return host->has(name); });
    }
    std::optional<ComponentStatus> status(const std::string& name) {
        return on_control([=, this]() -> std::optional<ComponentStatus> {
            for (const auto& entry : host->status())
                if (entry.name == name) return entry;
            return std::nullopt;
        });
    }

    std::size_t history_size() {
        std::lock_guard lock(mutex);
        return history.size();
    }

    // The first status of `name` at or after history[from] that `wanted` accepts, waiting up to
    // `timeout` (the default only bounds a hang).
    template <class Wanted>
    std::optional<Found> wait_for(const std::string& name, std::size_t from, Wanted wanted,
                                  std::chrono::milliseconds timeout = 10000ms) {
        std::unique_lock lock(mutex);
        std::optional<Found> found;
        changed.wait_for(lock, timeout, [&] {
            for (; from < history.size(); ++from) {
                if (history[from].status.name == name && wanted(history[from].status)) {
                    found = Found{from, history[from]};
                    return true;
                }
            }
            return false;
        });
        return found;
    }
    std::optional<Found> wait_for_state(const std::string& name, std::size_t from, State state,
                                        std::chrono::milliseconds timeout = 10000ms) {
        return wait_for(name, from, [state](const ComponentStatus& status) { return status.state == state; }, timeout);
    }

    // Every FAILED reason `name` showed, in order.
    std::vector<std::string> errors_of(const std::string& name) {
        std::lock_guard lock(mutex);
        std::vector<std::string> errors;
        for (const auto& snapshot : history) {
            if (snapshot.status.name == name && snapshot.status.state == State::Failed &&
                (errors.empty() || errors.back() != snapshot.status.error)) {
                errors.push_back(snapshot.status.error);
            }
        }
        return errors;
    }

    // Asks the crasher to go the way `way` names (0: it only counts the command).
    void crash(int way) {
        REQUIRE(way >= 0);
        diddy::command_t command{};
        command.x = way;
        bus.publish("TEST_CRASH", command);
    }

    // Installs the crasher isolated and waits for its first tick: its bus is up both ways.
    ComponentStatus install_crasher() {
        const Result installed = install("crasher", test_component("crasher"));
        INFO(installed.message);
        REQUIRE(installed.ok);
        const auto running = status("crasher").value();
        REQUIRE(running.state == State::Active);
        REQUIRE(running.child_pid > 0);
        REQUIRE(alive->next_count(running.child_pid));
        return running;
    }

    // The crasher crashes `way` (a negative way: the test sends its child host that signal)
    // and is restarted: FAILED with `expected` in its reason, then ACTIVE again in a new child
    // host. Returns its status after. A handler that throws (way 5, 6) leaves its
    // child host running until the restart replaces it.
    ComponentStatus crashes_and_comes_back(int way, const std::string& expected, int restarts = 1) {
        const bool child_dies = way != 5 && way != 6;
        const auto before = status("crasher").value();
        const std::size_t mark = history_size();
        const auto sent = SteadyClock::now();
        if (way < 0) {
            REQUIRE(::kill(before.child_pid, -way) == 0);
        } else {
            crash(way);
        }
        const auto failed = wait_for_state("crasher", mark, State::Failed);
        REQUIRE(failed);
        INFO("FAILED with: " << failed->status().error);
        CHECK_THAT(failed->status().error, Contains(expected));
        if (child_dies) {
            CHECK(failed->status().child_pid == 0);
        } else {
            CHECK(failed->status().child_pid == before.child_pid);
        }
        const auto back = wait_for(
            "crasher", failed->index,
            [&](const ComponentStatus& status) { return status.state == State::Active && status.restarts == restarts; });
        REQUIRE(back);
        const auto active = wait_for_state("crasher", failed->index, State::Active, 0ms).value();
        // How fast is a benchmark's figure (bench/diddy-bench/isolation_scenario.cpp), not a test's:
        // shown, not checked.
        INFO("crash to FAILED " << milliseconds(failed->snapshot.at - sent) << " ms, FAILED to ACTIVE "
                                << milliseconds(active.snapshot.at - failed->snapshot.at) << " ms");
        const auto after = status("crasher").value();
        CHECK(after.state == State::Active);
        CHECK(after.isolated);
        CHECK(after.restarts == restarts);
        CHECK(after.child_pid > 0);
        CHECK(after.child_pid != before.child_pid);
        CHECK(after.child_pid != ::getpid());
        CHECK(process_gone(before.child_pid));
        CHECK_THAT(after.warning, Contains("restarted " + std::to_string(restarts) + " time") &&
                                      Contains("after a failure") && Contains(expected));
        CHECK(alive->next_count(after.child_pid));  // it runs and talks
        return after;
    }
};

// With a child host program that is not there.
struct MissingChildHostFixture : IsolationFixture {
    MissingChildHostFixture() : IsolationFixture("/nonexistent/diddy-child-host") {}
};

}  // namespace

TEST_CASE_METHOD(IsolationFixture, "isolated: an installed instance runs in a child host and answers on the bus") {
    const Result reply = install("", test_component("echo_v1"));  // its name from a child host too
    INFO(reply.message);
    REQUIRE(reply.ok);
    CHECK_THAT(reply.message, Contains("installed and started echo 1.1") && Contains("in a child host (pid "));
    const auto echo = status("echo").value();
    CHECK(echo.state == State::Active);
    CHECK(echo.isolated);
    CHECK(echo.version == "1.1");
    CHECK(echo.restarts == 0);
    CHECK(echo.warning.empty());
    REQUIRE(echo.child_pid > 0);
    CHECK(echo.child_pid != ::getpid());
    CHECK(process_exists(echo.child_pid));
    CHECK(parent_of(echo.child_pid) == ::getpid());
    CHECK_THAT(reply.message, Contains("pid " + std::to_string(echo.child_pid) + ")"));

    EchoProbe probe(bus);
    auto pong = probe.ping();
    REQUIRE(pong);
    CHECK(pong->left == 1);
    CHECK(pong->right == 1);
    pong = probe.ping();
    REQUIRE(pong);
    CHECK(pong->right == 2);
}

TEST_CASE_METHOD(IsolationFixture, "isolated: its problems and its refusals reach the host's status") {
    // A pong (with the refusals) every 200 ms; a watchdog of 1 s, which a healthy child on a
    // busy machine does not miss.
    configure("echo", "[isolation]\nwatchdog_ms = 1000");
    REQUIRE(install("echo", test_component("echo_v1")).ok);
    EchoProbe probe(bus);
    std::size_t mark = history_size();
    REQUIRE(probe.ping(0.0, 2000ms, diddy::command_t::CANCEL));
    const auto worried = wait_for("echo", mark, [](const ComponentStatus& status) { return !status.problem.empty(); });
    REQUIRE(worried);
    CHECK(worried->status().problem == "asked to worry");
    CHECK(worried->status().state == State::Active);
    mark = history_size();
    REQUIRE(probe.ping(0.0, 2000ms, diddy::command_t::APPEND));
    CHECK(wait_for("echo", mark, [](const ComponentStatus& status) { return status.problem.empty(); }));

    probe.send_raw("TEST_PING", "not a command_t");
    const auto deadline = SteadyClock::now() + 10s;  // only bounds a hang
    std::vector<diddy::ChannelRefusals> refused;
    while (SteadyClock::now() < deadline) {
        refused = status("echo")->refused;
        if (!refused.empty()) break;
        std::this_thread::sleep_for(20ms);
    }
    REQUIRE(refused.size() == 1);
    CHECK(refused[0].channel == "TEST_PING");
    CHECK(refused[0].malformed == 1);
    CHECK_FALSE(refused[0].last.empty());
    REQUIRE(probe.ping());  // and it runs on
}

TEST_CASE_METHOD(IsolationFixture, "isolated: isolated = true in its table isolates an instance installed without the flag") {
    configure("echo", "isolated = true\n[isolation]\nwatchdog_ms = 500");
    const Result reply = install("", test_component("echo_v2"), true, false);
    INFO(reply.message);
    REQUIRE(reply.ok);
    const auto echo = status("echo").value();
    CHECK(echo.isolated);
    CHECK(echo.child_pid > 0);
    CHECK(echo.child_pid != ::getpid());
    EchoProbe probe(bus);
    auto pong = probe.ping();
    REQUIRE(pong);
    CHECK(pong->left == 2);

    configure("bad", "isolated = true\n[isolation]\nwatchdog_ms = 5");
    const Result refused = install("bad", test_component("echo_v1"), true, false);
    CHECK_FALSE(refused.ok);
    CHECK_THAT(refused.message, Contains("watchdog_ms = 5") && Contains("at least 20"));
    CHECK(status("bad")->state == State::Failed);
}

TEST_CASE_METHOD(IsolationFixture, "isolated: a crash kills only its child host and the host restarts it") {
    install_crasher();
    SECTION("a segfault") {
        crashes_and_comes_back(1, "SIGSEGV");
    }
    SECTION("an abort") {
        crashes_and_comes_back(2, "SIGABRT");
    }
    SECTION("an exception escaping a thread of its own") {
        const auto after = crashes_and_comes_back(4, "escaped a thread");
        CHECK_THAT(after.warning, Contains("SIGABRT") && Contains("thrown in the crasher's own thread"));
    }
    SECTION("a handler that throws: the child lives but the host restarts the component in a new one") {
        crashes_and_comes_back(6, "asked to throw");
    }
    SECTION("a SIGKILL from outside") {
        crashes_and_comes_back(-SIGKILL, "SIGKILL");
    }
    // This process lives on: the test got here.
}

TEST_CASE_METHOD(IsolationFixture, "isolated: a hung component is killed by the watchdog and restarted") {
    // Not the default (1000 ms), so the reason shows this one was used; long enough that a
    // healthy child on a busy machine does not miss it. How soon it fires is a benchmark's.
    configure("crasher", "[isolation]\nwatchdog_ms = 1500");
    install_crasher();
    const std::size_t mark = history_size();
    crashes_and_comes_back(3, "hung");
    CHECK(alive->wait_for_hangs(1));  // its handler did hang: it said so before it stuck
    const auto failed = wait_for_state("crasher", mark, State::Failed, 0ms).value();
    CHECK_THAT(failed.status().error, Contains("watchdog_ms") && Contains("1500 ms"));
}

TEST_CASE_METHOD(IsolationFixture, "isolated: running out of memory_limit_mb is named as such and restarted") {
    configure("crasher", "[isolation]\nmemory_limit_mb = 256");
    install_crasher();
    const auto after = crashes_and_comes_back(5, "memory_limit_mb = 256");
    CHECK_THAT(after.warning, Contains("bad_alloc"));
}

TEST_CASE_METHOD(IsolationFixture, "isolated: past restart_limit crashes in a row it stays FAILED until started") {
    configure("crasher", "[isolation]\nrestart_limit = 2");
    install_crasher();
    crashes_and_comes_back(2, "SIGABRT", 1);
    const auto second = crashes_and_comes_back(2, "SIGABRT", 2);

    const std::size_t mark = history_size();
    crash(2);
    const auto given_up = wait_for(
        "crasher", mark, [](const ComponentStatus& status) {
            return status.state == State::Failed && status.error.find("restart_limit") != std::string::npos;
        });
    REQUIRE(given_up);
    INFO(given_up->status().error);
    CHECK_THAT(given_up->status().error, Contains("SIGABRT") && Contains("3 times in a row") &&
                                             Contains("past its restart_limit of 2") &&
                                             Contains("diddy-ctl start crasher"));
    CHECK(process_gone(second.child_pid));
    std::this_thread::sleep_for(400ms);  // longer than the next delay (200 ms) would be
    auto stays = status("crasher").value();
    CHECK(stays.state == State::Failed);
    CHECK(stays.child_pid == 0);
    CHECK(stays.restarts == 2);
    CHECK_THAT(stays.error, Contains("restart_limit"));

    const Result started = start("crasher");
    INFO(started.message);
    REQUIRE(started.ok);
    const auto back = status("crasher").value();
    CHECK(back.state == State::Active);
    CHECK(back.error.empty());
    CHECK(back.child_pid > 0);
    CHECK(back.child_pid != second.child_pid);
    CHECK(alive->next_count(back.child_pid));
    // A user's start ended the row: it is restarted after a crash again.
    crashes_and_comes_back(2, "SIGABRT", 3);
}

TEST_CASE_METHOD(IsolationFixture, "isolated: a restart after a crash restores the state it saved last") {
    configure("crasher", "[isolation]\nsave_state_ms = 100");
    const auto running = install_crasher();
    for (int i = 0; i < 3; ++i) crash(0);  // heard and counted, no crash
    REQUIRE(alive->wait_for_count(running.child_pid, 3) == 3);
    REQUIRE(alive->wait_for_saved(3));  // the host has the save before the crash is heard
    const auto after = crashes_and_comes_back(2, "SIGABRT");
    // The crash command itself was heard too, but never saved: the count before it.
    CHECK(alive->next_count(after.child_pid) == 3);
}

TEST_CASE_METHOD(IsolationFixture, "isolated: a reload runs new code in a new child host and hands the state over") {
    REQUIRE(install("echo", test_component("echo_v1")).ok);
    const auto before = status("echo").value();
    EchoProbe probe(bus);
    REQUIRE(probe.ping());
    REQUIRE(probe.ping());

    const Result reloaded = reload("echo");
    INFO(reloaded.message);
    REQUIRE(reloaded.ok);
    CHECK_THAT(reloaded.message, Contains("reloaded echo 1.1") && Contains("in a child host (pid ") &&
                                     Contains("state handed over") && Contains("the old code left with its process"));
    const auto after = status("echo").value();
    CHECK(after.state == State::Active);
    CHECK(after.isolated);
    CHECK(after.warning.empty());
    CHECK(after.child_pid > 0);
    CHECK(after.child_pid != before.child_pid);
    CHECK_THAT(reloaded.message, Contains("pid " + std::to_string(after.child_pid) + ")"));
    CHECK(process_gone(before.child_pid));
    auto pong = probe.ping();
    REQUIRE(pong);
    CHECK(pong->right == 3);  // the count went on in the new process
}

// Only the first copy of echo_pinned this process loads is pinned (its STB_GNU_UNIQUE symbols
// bind to it; later copies bind to the same ones): no other test here loads it in-process.
TEST_CASE_METHOD(IsolationFixture, "isolated: isolate() moves an in-process instance whose library stays mapped into a child host") {
    const Result installed = install("", test_component("echo_pinned"), true, false);
    INFO(installed.message);
    REQUIRE(installed.ok);
    auto echo = status("echo").value();
    CHECK_FALSE(echo.isolated);
    CHECK(echo.child_pid == 0);
    EchoProbe probe(bus);
    REQUIRE(probe.ping());

    const Result reloaded = reload("echo");
    INFO(reloaded.message);
    REQUIRE(reloaded.ok);
    CHECK_THAT(reloaded.message, Contains("WARNING") && Contains("diddy-ctl isolate echo"));
    CHECK_THAT(status("echo")->warning, Contains("diddy-ctl isolate echo"));
    auto pong = probe.ping();
    REQUIRE(pong);
    CHECK(pong->right == 2);

    const Result isolated = isolate("echo");
    INFO(isolated.message);
    REQUIRE(isolated.ok);
    CHECK_THAT(isolated.message, Contains("restarted echo isolated") && Contains("in a child host (pid ") &&
                                     Contains("state handed over"));
    CHECK_THAT(isolated.message, !Contains("the old code left with its process"));
    CHECK_THAT(status("echo")->warning, !Contains("diddy-ctl isolate"));
    echo = status("echo").value();
    CHECK(echo.state == State::Active);
    CHECK(echo.isolated);
    CHECK(echo.child_pid > 0);
    CHECK(echo.child_pid != ::getpid());
    CHECK(process_exists(echo.child_pid));
    pong = probe.ping();
    REQUIRE(pong);
    CHECK(pong->right == 3);  // the state came along
    pong = probe.ping();      // and only the child answers
    REQUIRE(pong);
    CHECK(pong->right == 4);

    const Result again = isolate("echo");
    CHECK_FALSE(again.ok);
    CHECK_THAT(again.message, Contains("runs isolated already") && Contains("diddy-ctl reload echo"));

    // Its next reload is of a child host's code: nothing stays mapped, no warning.
    const Result next = reload("echo");
    INFO(next.message);
    REQUIRE(next.ok);
    CHECK_THAT(next.message, Contains("the old code left with its process"));
    CHECK(status("echo")->warning.empty());
}

TEST_CASE_METHOD(IsolationFixture, "isolated: uninstall ends the child host") {
    REQUIRE(install("echo", test_component("echo_v1")).ok);
    const int pid = status("echo")->child_pid;
    REQUIRE(process_exists(pid));
    const Result uninstalled = uninstall("echo");
    INFO(uninstalled.message);
    REQUIRE(uninstalled.ok);
    CHECK_THAT(uninstalled.message, Contains("uninstalled echo"));
    CHECK(process_gone(pid));
    CHECK_FALSE(has("echo"));
    EchoProbe probe(bus);
    CHECK_FALSE(probe.ping(0.0, 300ms));
}

TEST_CASE_METHOD(IsolationFixture, "isolated: stop keeps the child host and start runs the same one again") {
    configure("echo", "[isolation]\nwatchdog_ms = 1000");  // a healthy child on a busy machine does not miss it
    REQUIRE(install("echo", test_component("echo_v1")).ok);
    const int pid = status("echo")->child_pid;
    EchoProbe probe(bus);
    REQUIRE(probe.ping());

    REQUIRE(stop("echo").ok);
    auto echo = status("echo").value();
    CHECK(echo.state == State::Resolved);
    CHECK(echo.child_pid == pid);  // the component is constructed in it still
    CHECK(process_exists(pid));
    CHECK_FALSE(probe.ping(0.0, 300ms));  // stopped: it hears nothing
    std::this_thread::sleep_for(1500ms);  // past its watchdog: a stopped component is not hung
    CHECK(status("echo")->state == State::Resolved);

    REQUIRE(start("echo").ok);
    echo = status("echo").value();
    CHECK(echo.state == State::Active);
    CHECK(echo.child_pid == pid);
    CHECK(echo.restarts == 0);
    auto pong = probe.ping();
    REQUIRE(pong);
    CHECK(pong->right == 2);  // the same object: its count went on
}

TEST_CASE_METHOD(IsolationFixture, "isolated: a child host that dies while its instance is stopped leaves it FAILED until started") {
    REQUIRE(install("echo", test_component("echo_v1")).ok);
    const int pid = status("echo")->child_pid;
    REQUIRE(stop("echo").ok);
    const std::size_t mark = history_size();
    REQUIRE(::kill(pid, SIGKILL) == 0);
    const auto failed = wait_for_state("echo", mark, State::Failed);
    REQUIRE(failed);
    CHECK_THAT(failed->status().error, Contains("pid " + std::to_string(pid)) && Contains("SIGKILL"));
    std::this_thread::sleep_for(300ms);  // past a first restart's delay: it was not meant to run
    const auto stays = status("echo").value();
    CHECK(stays.state == State::Failed);
    CHECK(stays.restarts == 0);
    CHECK(stays.child_pid == 0);

    const Result started = start("echo");
    INFO(started.message);
    REQUIRE(started.ok);
    const auto back = status("echo").value();
    CHECK(back.state == State::Active);
    CHECK(back.child_pid > 0);
    CHECK(back.child_pid != pid);
    EchoProbe probe(bus);
    CHECK(probe.ping());
}

TEST_CASE_METHOD(IsolationFixture, "isolated: a reload of an instance whose child host died hands over the state it saved last") {
    configure("crasher", "[isolation]\nrestart_limit = 0\nsave_state_ms = 50");  // no restart: it stays FAILED
    const auto running = install_crasher();
    for (int i = 0; i < 2; ++i) crash(0);
    REQUIRE(alive->wait_for_count(running.child_pid, 2) == 2);
    REQUIRE(alive->wait_for_saved(2));  // the host has the save before the crash is heard
    const std::size_t mark = history_size();
    crash(2);
    const auto given_up = wait_for(
        "crasher", mark, [](const ComponentStatus& status) {
            return status.state == State::Failed && status.error.find("restart_limit of 0") != std::string::npos;
        });
    REQUIRE(given_up);
    const Result reloaded = reload("crasher");
    INFO(reloaded.message);
    REQUIRE(reloaded.ok);
    CHECK_THAT(reloaded.message, Contains("state handed over"));
    const auto after = status("crasher").value();
    CHECK(after.state == State::Active);
    CHECK(after.child_pid > 0);
    CHECK(after.child_pid != running.child_pid);
    CHECK(alive->next_count(after.child_pid) == 2);
}

TEST_CASE_METHOD(IsolationFixture, "isolated: uninstall during the delay before a restart calls the restart off") {
    configure("crasher", "[isolation]\nrestart_delay_ms = 300");
    install_crasher();
    const std::size_t mark = history_size();
    crash(2);
    REQUIRE(wait_for_state("crasher", mark, State::Failed));
    REQUIRE(uninstall("crasher").ok);
    const std::size_t after_uninstall = history_size();
    std::this_thread::sleep_for(500ms);  // past the restart's delay
    CHECK_FALSE(has("crasher"));
    CHECK_FALSE(wait_for_state("crasher", after_uninstall, State::Installed, 0ms));
}

// A stop of a FAILED instance whose restart is due calls the restart off.
TEST_CASE_METHOD(IsolationFixture, "isolated: stop during the delay before a restart calls the restart off") {
    configure("crasher", "[isolation]\nrestart_delay_ms = 300");
    install_crasher();
    const std::size_t mark = history_size();
    crash(2);
    REQUIRE(wait_for_state("crasher", mark, State::Failed));
    const Result stopped = stop("crasher");
    INFO("stop: " << stopped.message);
    CHECK(stopped.ok);
    CHECK_THAT(stopped.message, Contains("its restart is called off"));
    std::this_thread::sleep_for(500ms);  // past the restart's delay
    const auto after = status("crasher").value();
    CHECK(after.state == State::Failed);
    CHECK(after.restarts == 0);
}

TEST_CASE_METHOD(IsolationFixture, "isolated: a hung handler without a watchdog fails its stop and its child host is not reused") {
    configure("crasher", "[isolation]\nwatchdog_ms = 0");
    const auto running = install_crasher();
    crash(3);
    REQUIRE(alive->wait_for_hangs(1));  // its handler hangs from now on
    CHECK_FALSE(alive->next_count(running.child_pid, 300ms));  // its thread is stuck: no tick
    CHECK(status("crasher")->state == State::Active);  // nobody watches

    const auto asked = SteadyClock::now();
    const Result stopped = stop("crasher");
    INFO(stopped.message);
    CHECK(SteadyClock::now() - asked >= 1900ms);  // the hook timeout: 2000 ms
    CHECK_THAT(stopped.message, Contains("still running"));
    auto failed = status("crasher").value();
    CHECK(failed.state == State::Failed);
    CHECK(failed.child_pid == 0);  // killed: its thread is stuck in there, it cannot be started again
    CHECK(process_gone(running.child_pid));

    const Result reloaded = reload("crasher");  // unlike an in-process instance: it is not wedged for good
    INFO(reloaded.message);
    REQUIRE(reloaded.ok);
    const auto after = status("crasher").value();
    CHECK(after.state == State::Active);
    CHECK(after.child_pid != running.child_pid);
    CHECK(process_gone(running.child_pid));
    CHECK(alive->next_count(after.child_pid));
}

TEST_CASE_METHOD(MissingChildHostFixture, "isolated: without its child host program install says which program and what to do") {
    SECTION("named by its library") {
        const Result reply = install("", test_component("echo_v1"));
        CHECK_FALSE(reply.ok);
        CHECK_THAT(reply.message, Contains("no child host program at /nonexistent/diddy-child-host") &&
                                      Contains("build it with cmake --build build, or install both"));
        CHECK_FALSE(has("echo"));
    }
    SECTION("named by the request") {
        const Result reply = install("echo", test_component("echo_v1"));
        CHECK_FALSE(reply.ok);
        CHECK_THAT(reply.message, Contains("installed echo but it FAILED") &&
                                      Contains("/nonexistent/diddy-child-host") && Contains("build it with"));
        const auto echo = status("echo").value();
        CHECK(echo.state == State::Failed);
        CHECK_THAT(echo.error, Contains("/nonexistent/diddy-child-host"));
        CHECK(echo.child_pid == 0);
    }
    // In-process instances do not need it.
    REQUIRE(install("other", test_component("echo_v2"), true, false).ok);
}
