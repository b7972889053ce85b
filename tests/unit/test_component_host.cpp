#include "bus_probe.hpp"
#include "component_host.hpp"
#include "load_list.hpp"
#include "wall_clock.hpp"

#include <catch2/catch.hpp>

#include <diddy/command_t.hpp>

#include <condition_variable>
#include <fstream>
#include <thread>
#include <mutex>

using namespace diddy::host;
using diddy::Result;
using diddy::runtime::Bus;
using diddy::runtime::WallClock;
using diddy::test::EchoProbe;
using diddy::test::ScratchDirectory;
using diddy::test::test_component;
namespace fs = std::filesystem;

namespace {

// A ComponentHost on an in-process bus, with the test thread as its control thread; its
// components each on a thread of their own, or (shared_thread) all on one.
struct HostFixture {
    ScratchDirectory scratch;
    Bus bus{"memq://"};
    WallClock clock;
    std::mutex mutex;
    std::condition_variable reported;
    std::vector<std::pair<std::string, std::string>> failures;
    std::vector<uint64_t> failed_loads;
    std::map<std::string, std::string> config_text;  // instance name -> TOML of its section
    std::unique_ptr<ComponentHost> host;

    // robot: [host] robot, the robot of every instance whose table names none.
    explicit HostFixture(bool shared_thread = false, std::string robot = "") {
        ComponentHostSettings settings;
        settings.host_name = "test-host";
        settings.robot = std::move(robot);
        settings.shared_thread = shared_thread;
        settings.private_directory = scratch.path() / "private";
        settings.instance.hook_timeout = std::chrono::milliseconds(2000);
        settings.directories = ComponentDirectories({TEST_COMPONENT_DIR, scratch.path()});
        settings.config_for = [this](const std::string& name) {
            return diddy::Config(name, toml::parse(config_text[name]));
        };
        host = std::make_unique<ComponentHost>(bus, clock, nullptr, settings, [this](const std::string& name, uint64_t load, const std::string& why) {
            std::lock_guard lock(mutex);
            failures.emplace_back(name, why);
            failed_loads.push_back(load);
            reported.notify_all();
        });
        bus.start();
    }
    ~HostFixture() {
        host.reset();
        bus.stop();
    }

    std::optional<ComponentStatus> status(const std::string& name) const {
        for (const auto& entry : host->status())
            if (entry.name == name) return entry;
        return std::nullopt;
    }
    State state(const std::string& name) const { return status(name).value().state; }

    bool wait_for_failure(std::chrono::milliseconds timeout) {
        std::unique_lock lock(mutex);
        return reported.wait_for(lock, timeout, [&] { return !failures.empty(); });
    }
};

// The guarantees a thread of one's own gives a component, which the shared thread must keep:
// the tests of them run in both modes.
struct EachOwnThread {
    static constexpr bool shared = false;
};
struct OneSharedThread {
    static constexpr bool shared = true;
};
struct RobotHostFixture : HostFixture {
    RobotHostFixture() : HostFixture(false, "r7") {}
};

template <class Threads>
struct ThreadsFixture : HostFixture {
    ThreadsFixture() : HostFixture(Threads::shared) {}
};

// Waits for the file a component touches (the slow one's entered_path, marker_path); the
// timeout only bounds a hang.
bool wait_for_file(const fs::path& path, std::chrono::milliseconds timeout = std::chrono::milliseconds(10000)) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (!fs::exists(path)) {
        if (std::chrono::steady_clock::now() > deadline) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return true;
}

// The slow component's gate_path: its handlers wait until the test opens it. Opened at the
// latest when the test ends (also on a failed REQUIRE), so no handler is left waiting.
class Gate {
public:
    explicit Gate(fs::path path) : path_(std::move(path)) {}
    ~Gate() { open(); }
    Gate(const Gate&) = delete;
    Gate& operator=(const Gate&) = delete;
    void open() {
        if (!fs::exists(path_)) std::ofstream(path_) << "open\n";
    }
    const fs::path& path() const { return path_; }

private:
    fs::path path_;
};

// The slow component's config: entered, gated, then sleep_ms, then the marker (if any).
std::string slow_config(const fs::path& entered, const Gate& gate, int sleep_ms, const fs::path& marker = {}) {
    std::string text = "sleep_ms = " + std::to_string(sleep_ms) + "\nentered_path = '" + entered.string() +
                       "'\ngate_path = '" + gate.path().string() + "'";
    if (!marker.empty()) text += "\nmarker_path = '" + marker.string() + "'";
    return text;
}

}  // namespace

TEST_CASE_METHOD(HostFixture, "an installed component is ACTIVE and answers on the bus") {
    Result reply = host->install("", test_component("echo_v1"));
    INFO(reply.message);
    REQUIRE(reply.ok);
    CHECK(state("echo") == State::Active);
    CHECK(status("echo")->version == "1.1");
    EchoProbe probe(bus);
    auto pong = probe.ping();
    REQUIRE(pong);
    CHECK(pong->left == 1);
    CHECK(pong->right == 1);
}

TEST_CASE_METHOD(HostFixture, "illegal requests are refused and change nothing") {
    REQUIRE(host->install("", test_component("echo_v1")).ok);
    const auto before = status("echo").value();

    Result start_again = host->start("echo");
    CHECK_FALSE(start_again.ok);
    CHECK_THAT(start_again.message, Catch::Contains("echo is ACTIVE already"));
    CHECK(state("echo") == State::Active);
    CHECK(status("echo")->since_utime == before.since_utime);

    REQUIRE(host->stop("echo").ok);
    CHECK(state("echo") == State::Resolved);
    Result stop_again = host->stop("echo");
    CHECK_FALSE(stop_again.ok);
    CHECK_THAT(stop_again.message, Catch::Contains("RESOLVED and not running"));
    CHECK(state("echo") == State::Resolved);

    Result unknown = host->start("nobody");
    CHECK_FALSE(unknown.ok);
    CHECK_THAT(unknown.message, Catch::Contains("no component named 'nobody'") && Catch::Contains("it has: echo"));
}

TEMPLATE_TEST_CASE_METHOD(ThreadsFixture, "a stopped component hears nothing: started again it answers again", "", EachOwnThread, OneSharedThread) {
    REQUIRE(this->host->install("", test_component("echo_v1")).ok);
    EchoProbe probe(this->bus);
    REQUIRE(probe.ping());
    REQUIRE(this->host->stop("echo").ok);
    CHECK_FALSE(probe.ping(0.0, std::chrono::milliseconds(300)));
    REQUIRE(this->host->start("echo").ok);
    auto pong = probe.ping();
    REQUIRE(pong);
    CHECK(pong->right == 2);  // the same object: its count went on
}

TEST_CASE_METHOD(HostFixture, "two components may not share a name: one library runs as two instances") {
    REQUIRE(host->install("", test_component("echo_v1")).ok);
    Result duplicate = host->install("", test_component("echo_v2"));
    CHECK_FALSE(duplicate.ok);
    CHECK_THAT(duplicate.message, Catch::Contains("a component named 'echo' is already installed") &&
                                      Catch::Contains("give this instance its own name"));
    CHECK(host->status().size() == 1);

    REQUIRE(host->install("echo_b", test_component("echo_v1")).ok);
    CHECK(state("echo") == State::Active);
    CHECK(state("echo_b") == State::Active);
    REQUIRE(host->stop("echo").ok);
    EchoProbe probe(bus);
    auto pong = probe.ping();  // only echo_b answers
    REQUIRE(pong);
    CHECK(pong->right == 1);
}

TEST_CASE_METHOD(HostFixture, "each instance reads its own config section") {
    config_text["strict"] = "greeting = 42";  // echo reads greeting as a string in its constructor
    REQUIRE(host->install("", test_component("echo_v1")).ok);
    Result reply = host->install("strict", test_component("echo_v1"));
    CHECK_FALSE(reply.ok);
    CHECK_THAT(reply.message, Catch::Contains("[strict] greeting: expected a string, found integer"));
    CHECK(state("strict") == State::Failed);
    CHECK_THAT(status("strict")->error, Catch::Contains("greeting"));
    CHECK(state("echo") == State::Active);

    // Fixed config, then start: the host loads it anew and reads the config again.
    config_text["strict"] = "greeting = 'hi'";
    REQUIRE(host->start("strict").ok);
    CHECK(state("strict") == State::Active);
}

TEST_CASE_METHOD(HostFixture, "a component whose start throws is FAILED with the message: the others keep running") {
    REQUIRE(host->install("", test_component("echo_v1")).ok);
    Result reply = host->install("", test_component("throws_in_start"));
    CHECK_FALSE(reply.ok);
    CHECK_THAT(reply.message, Catch::Contains("the motors are on fire"));
    CHECK(state("throws_in_start") == State::Failed);
    CHECK_THAT(status("throws_in_start")->error, Catch::Contains("on_start threw: the motors are on fire"));
    CHECK(state("echo") == State::Active);
    EchoProbe probe(bus);
    CHECK(probe.ping());
}

TEMPLATE_TEST_CASE_METHOD(ThreadsFixture, "a handler that throws makes its component FAILED and no one else", "", EachOwnThread, OneSharedThread) {
    this->config_text["fragile"] = "throw_on_x = 13.0";
    REQUIRE(this->host->install("fragile", test_component("echo_v1")).ok);
    REQUIRE(this->host->install("", test_component("echo_v2")).ok);
    EchoProbe probe(this->bus);
    probe.ping(13.0, std::chrono::milliseconds(300));
    REQUIRE(this->wait_for_failure(std::chrono::milliseconds(2000)));
    CHECK(this->failures.front().first == "fragile");
    CHECK_THAT(this->failures.front().second, Catch::Contains("ping with x = 13"));
    this->host->fail(this->failures.front().first, this->failed_loads.front(), this->failures.front().second);  // what the control thread does
    CHECK(this->state("fragile") == State::Failed);
    CHECK(this->state("echo") == State::Active);
    auto pong = probe.ping();
    REQUIRE(pong);
    CHECK(pong->left == 2);  // only echo (v2) answers now
}

TEST_CASE_METHOD(HostFixture, "bad libraries are refused and nothing is installed") {
    REQUIRE(host->install("", test_component("echo_v1")).ok);
    for (const fs::path& bad : {fs::path("/no/such.so"), fs::path(LIBM_PATH), test_component("wrong_abi"),
                                test_component("not_a_component")}) {
        Result reply = host->install("", bad);
        INFO(bad);
        CHECK_FALSE(reply.ok);
        CHECK_THAT(reply.message, Catch::Contains("cannot load " + bad.string()));
    }
    CHECK(host->status().size() == 1);
    CHECK(state("echo") == State::Active);
}

TEMPLATE_TEST_CASE_METHOD(ThreadsFixture, "reload swaps in the rebuilt library with its state and unmaps the old code", "", EachOwnThread, OneSharedThread) {
    // The file the "build" writes: v1 first, then v2 copied over it in place.
    const fs::path built = this->scratch.path() / "echo.so";
    fs::copy_file(test_component("echo_v1"), built);
    REQUIRE(this->host->install("", built).ok);
    EchoProbe probe(this->bus);
    auto before = probe.ping();
    REQUIRE(before);
    CHECK(before->left == 1);

    fs::copy_file(test_component("echo_v2"), built, fs::copy_options::overwrite_existing);
    Result reply = this->host->reload("echo");
    INFO(reply.message);
    REQUIRE(reply.ok);
    CHECK_THAT(reply.message, Catch::Contains("old library unmapped") && Catch::Contains("state handed over"));
    CHECK(this->state("echo") == State::Active);
    CHECK(this->status("echo")->version == "1.2");

    auto after = probe.ping();
    REQUIRE(after);
    CHECK(after->left == 2);   // new behaviour, without restarting the host
    CHECK(after->right == 2);  // the count survived the reload
}

TEST_CASE_METHOD(HostFixture, "a reload that cannot unmap the old code says so in the reply and the status") {
    REQUIRE(host->install("", test_component("echo_pinned")).ok);
    Result reply = host->reload("echo");
    REQUIRE(reply.ok);
    CHECK_THAT(reply.message, Catch::Contains("WARNING") && Catch::Contains("still mapped"));
    CHECK_THAT(status("echo")->warning, Catch::Contains("still mapped"));
    CHECK(status("echo")->error.empty());  // it runs: a warning, not a failure
}

TEST_CASE_METHOD(HostFixture, "messages dropped for a component whose queue is full are counted in its status") {
    bus.set_in_host_delivery(true);  // no UDP in between: every message reaches the component's queue
    const fs::path entered = scratch.path() / "entered";
    Gate gate(scratch.path() / "gate");
    config_text["slow"] = slow_config(entered, gate, 0);
    REQUIRE(host->install("", test_component("slow")).ok);
    CHECK(status("slow")->dropped == 0);
    diddy::command_t command{};
    bus.publish("TEST_SLOW", command);
    REQUIRE(wait_for_file(entered));  // its handler holds the first message until the gate opens
    // In-host delivery queues each message on the publishing thread, and a full queue drops
    // and counts there too: so once publish() returns, the count is final. Of the next 10,099,
    // 10,000 wait (queue_limit) and the 99 oldest are dropped.
    for (int i = 0; i < 10099; ++i) bus.publish("TEST_SLOW", command);
    CHECK(status("slow")->dropped == 99);
    gate.open();
}

TEST_CASE_METHOD(HostFixture, "a RESOLVED component stays RESOLVED through a reload") {
    REQUIRE(host->install("", test_component("echo_v1"), false).ok);
    CHECK(state("echo") == State::Resolved);
    REQUIRE(host->reload("echo").ok);
    CHECK(state("echo") == State::Resolved);
}

TEST_CASE_METHOD(HostFixture, "the load list starts its instances but those of not_started, which stay RESOLVED") {
    load_all(*host,
             {{"", test_component("echo_v1")}, {"echo_b", test_component("echo_v1")},
              {"echo_c", test_component("echo_v1")}, {"gone", scratch.path() / "absent.so"}},
             {"echo_b", "echo", "gone"});  // by the component's own name too; a load that failed still counts
    CHECK(state("echo") == State::Resolved);
    CHECK(state("echo_b") == State::Resolved);
    CHECK(state("echo_c") == State::Active);
    CHECK_FALSE(status("gone"));
    EchoProbe probe(bus);
    auto pong = probe.ping();  // only echo_c listens
    REQUIRE(pong);
    CHECK(pong->right == 1);

    Result started = host->start("echo_b");  // what diddy-ctl start echo_b asks for
    INFO(started.message);
    REQUIRE(started.ok);
    CHECK(state("echo_b") == State::Active);
    CHECK(state("echo") == State::Resolved);
}

TEST_CASE_METHOD(HostFixture, "a load list may name a component by its path in a component directory") {
    // As the shipped configs do ("hw/thunderborg.so"), so that one file serves a build tree and
    // an installed prefix, from whatever working directory the host is started in.
    load_all(*host, {{"", "echo_v1.so"}, {"echo_b", scratch.path() / "elsewhere" / ".." / "absent.so"}}, {});
    CHECK(state("echo") == State::Active);
    CHECK(fs::path(status("echo")->path) == test_component("echo_v1"));
    CHECK_FALSE(status("echo_b"));
}

TEST_CASE_METHOD(HostFixture, "an install request's relative path is looked for in the component directories") {
    // diddy-ctl install hw/thunderborg.so, sent to a host started in another folder.
    const Result installed = host->install("", "echo_v1.so", true);
    INFO(installed.message);
    CHECK(installed.ok);
    CHECK(fs::path(status("echo")->path) == test_component("echo_v1"));
    const Result missing = host->install("", "no_such_component.so", true);
    CHECK_FALSE(missing.ok);
    CHECK_THAT(missing.message, Catch::Contains("cannot load no_such_component.so: no such file in the host's working directory ") &&
                                    Catch::Contains("nor in the component directories of this host"));
}

TEST_CASE_METHOD(HostFixture, "a not_started name that is no loaded instance is refused before anything starts") {
    CHECK_THROWS_WITH(load_all(*host, {{"", test_component("echo_v1")}, {"echo_b", test_component("echo_v1")}},
                               {"echo_b", "mag_b"}),
                      Catch::Contains("[host] not_started names \"mag_b\", which is not one of the loaded instances "
                                      "(echo, echo_b); name one of them, or load it under that name: "
                                      "load = [\"mag_b=PATH\"]"));
    CHECK(state("echo") == State::Resolved);
    CHECK(state("echo_b") == State::Resolved);
    CHECK_THROWS_WITH(check_not_started({"echo"}, {}), Catch::Contains("loaded instances (none)"));
    CHECK_NOTHROW(check_not_started({}, {}));
}

TEST_CASE_METHOD(HostFixture, "uninstall stops the component then unloads and forgets it") {
    REQUIRE(host->install("", test_component("echo_v1")).ok);
    Result reply = host->uninstall("echo");
    REQUIRE(reply.ok);
    CHECK_THAT(reply.message, Catch::Contains("library unmapped"));
    CHECK(host->status().empty());
    CHECK(fs::is_empty(scratch.path() / "private"));
    EchoProbe probe(bus);
    CHECK_FALSE(probe.ping(0.0, std::chrono::milliseconds(300)));
    CHECK(host->install("", test_component("echo_v1")).ok);  // and can come back
}

TEMPLATE_TEST_CASE_METHOD(ThreadsFixture, "stop_all stops the last started component first", "", EachOwnThread, OneSharedThread) {
    REQUIRE(this->host->install("first", test_component("echo_v1")).ok);
    REQUIRE(this->host->install("second", test_component("echo_v1")).ok);
    std::vector<std::string> stopped;
    this->host->on_change([&] {
        for (const auto& entry : this->host->status())
            if (entry.state == State::Stopping) stopped.push_back(entry.name);
    });
    this->host->stop_all();
    CHECK(stopped == std::vector<std::string>{"second", "first"});
    CHECK(this->state("first") == State::Resolved);
    CHECK(this->state("second") == State::Resolved);
}

namespace {

void send_slow_request(Bus& bus) {
    diddy::command_t request{};
    bus.publish("TEST_SLOW", request);
}

}  // namespace

TEMPLATE_TEST_CASE_METHOD(ThreadsFixture, "a slow component delays no other component", "", EachOwnThread, OneSharedThread) {
    const fs::path entered = this->scratch.path() / "entered";
    Gate gate(this->scratch.path() / "gate");
    this->config_text["slow"] = slow_config(entered, gate, 0);
    REQUIRE(this->host->install("", test_component("slow")).ok);
    REQUIRE(this->host->install("", test_component("echo_v1")).ok);
    send_slow_request(this->bus);
    REQUIRE(wait_for_file(entered));
    // slow stays inside its handler until the gate opens. echo answers because it has a thread
    // of its own, or on a shared thread because the watchdog gave slow the thread it blocks:
    // without either it could not answer at all. The timeout only bounds a hang.
    EchoProbe probe(this->bus);
    for (int i = 0; i < 3; ++i) REQUIRE(probe.ping(0.0, std::chrono::milliseconds(10000)));
    CHECK(this->state("slow") == State::Active);
    gate.open();
}

TEMPLATE_TEST_CASE_METHOD(ThreadsFixture, "stop returns only after the running handler has finished", "", EachOwnThread, OneSharedThread) {
    const fs::path entered = this->scratch.path() / "entered";
    const fs::path marker = this->scratch.path() / "handler-finished";
    Gate gate(this->scratch.path() / "gate");
    this->config_text["slow"] = slow_config(entered, gate, 300, marker);
    REQUIRE(this->host->install("", test_component("slow")).ok);
    send_slow_request(this->bus);
    REQUIRE(wait_for_file(entered));
    REQUIRE_FALSE(fs::exists(marker));
    // The handler may go on only once stop() has begun (slow is STOPPING), and then takes
    // 300 ms more: a stop() that did not wait for it would return before the marker is there.
    this->host->on_change([&] {
        if (this->status("slow") && this->state("slow") == State::Stopping) gate.open();
    });
    const Result stopped = this->host->stop("slow");
    this->host->on_change(nullptr);  // it uses the gate, which goes with this test
    REQUIRE(stopped.ok);
    CHECK(fs::exists(marker));
    CHECK(this->state("slow") == State::Resolved);
}

TEMPLATE_TEST_CASE_METHOD(ThreadsFixture, "a handler that never returns in time leaves its component FAILED and the host working", "", EachOwnThread, OneSharedThread) {
    // The fixture's hook_timeout (2 s) bounds how long stop() waits; the gate holds the
    // handler past it, however slow the machine.
    const fs::path entered = this->scratch.path() / "entered";
    const fs::path marker = this->scratch.path() / "handler-finished";
    Gate gate(this->scratch.path() / "gate");
    this->config_text["slow"] = slow_config(entered, gate, 0, marker);
    REQUIRE(this->host->install("", test_component("slow")).ok);
    REQUIRE(this->host->install("", test_component("echo_v1")).ok);
    send_slow_request(this->bus);
    REQUIRE(wait_for_file(entered));
    Result stopped = this->host->stop("slow");
    CHECK_FALSE(stopped.ok);
    CHECK_THAT(stopped.message, Catch::Contains("still running") && Catch::Contains("stays loaded"));
    CHECK(this->state("slow") == State::Failed);
    Result reload = this->host->reload("slow");
    CHECK_FALSE(reload.ok);
    CHECK_THAT(reload.message, Catch::Contains("wedged"));
    EchoProbe probe(this->bus);
    CHECK(probe.ping());
    gate.open();
    CHECK(wait_for_file(marker));  // the handler ends before the test does
}

TEST_CASE_METHOD(HostFixture, "a library outside the component directories is never opened") {
    // Any process on the bus can ask for an install, and a library's constructors run at dlopen.
    const fs::path outside = fs::temp_directory_path() / ("diddy-outside-" + std::to_string(getpid()) + ".so");
    fs::copy_file(test_component("echo_v1"), outside, fs::copy_options::overwrite_existing);
    for (const fs::path& hostile : {outside, fs::path("/etc/passwd"), fs::path("/dev/zero"), fs::path(LIBM_PATH),
                                    scratch.path() / ".." / outside.filename()}) {
        INFO(hostile);
        Result refused = host->install("", hostile);
        CHECK_FALSE(refused.ok);
        CHECK_THAT(refused.message, Catch::Contains("not in a component directory of this host") &&
                                        Catch::Contains("component_dirs") && Catch::Contains(TEST_COMPONENT_DIR));
    }
    // A symlink in a component directory to a file outside is judged by where it leads.
    fs::create_symlink(outside, scratch.path() / "link.so");
    CHECK_THAT(host->install("", scratch.path() / "link.so").message, Catch::Contains("not in a component directory"));
    // And `..` after a symlink climbs from where the link leads, not from the link: as text,
    // scratch/into/../evil.so would be scratch/evil.so, inside.
    const fs::path elsewhere = fs::temp_directory_path() / ("diddy-elsewhere-" + std::to_string(getpid()));
    fs::create_directories(elsewhere / "deep");
    fs::copy_file(test_component("echo_v1"), elsewhere / "evil.so", fs::copy_options::overwrite_existing);
    fs::create_symlink(elsewhere / "deep", scratch.path() / "into");
    CHECK_THAT(host->install("", scratch.path() / "into" / ".." / "evil.so").message,
               Catch::Contains("not in a component directory"));
    CHECK(host->status().empty());
    fs::remove(outside);
    fs::remove_all(elsewhere);
}

TEST_CASE_METHOD(HostFixture, "a config key the component never reads makes it FAILED, naming the key and the known ones") {
    config_text["typo"] = "greetng = 'hi'";
    Result reply = host->install("typo", test_component("echo_v1"));
    CHECK_FALSE(reply.ok);
    CHECK_THAT(reply.message, Catch::Contains("unknown key 'greetng' (did you mean greeting?)"));
    CHECK(state("typo") == State::Failed);
    CHECK_THAT(status("typo")->error, Catch::Contains("the keys it reads: greeting, throw_on_x, tick_ms"));
    config_text["typo"] = "greeting = 'hi'";  // fixed, then started: loaded and read anew
    REQUIRE(host->start("typo").ok);
}

TEST_CASE_METHOD(HostFixture, "a reported problem, a FAILED reason and a warning are separate fields") {
    REQUIRE(host->install("", test_component("echo_v1")).ok);
    host->note_problem("echo", 1, "sensor silent");
    CHECK(status("echo")->problem == "sensor silent");
    CHECK(status("echo")->error.empty());
    host->fail("echo", 1, "a handler threw: boom");
    CHECK(status("echo")->error == "a handler threw: boom");
    CHECK(status("echo")->problem.empty());  // it no longer runs: no live problem
    CHECK(status("echo")->warning.empty());
}

TEST_CASE_METHOD(HostFixture, "a failure or a problem of the code before a reload does not touch the code after it") {
    REQUIRE(host->install("", test_component("echo_v1")).ok);
    REQUIRE(host->reload("echo").ok);  // load 2 runs now
    host->fail("echo", 1, "the old code's last handler threw");
    CHECK(state("echo") == State::Active);
    host->note_problem("echo", 1, "an old worry");
    CHECK(status("echo")->problem.empty());
    host->note_problem("echo", 2, "a new worry");
    CHECK(status("echo")->problem == "a new worry");
}

TEST_CASE_METHOD(HostFixture, "an instance serving a robot works on its robot's channels, the others on the bare ones") {
    config_text["echo_r1"] = "robot = 'r1'\ngreeting = 'hi'";
    REQUIRE(host->install("echo_r1", test_component("echo_v1")).ok);
    REQUIRE(host->install("", test_component("echo_v1")).ok);
    CHECK(status("echo_r1")->robot == "r1");
    CHECK(status("echo")->robot.empty());
    EchoProbe robot_one(bus, "r1");
    EchoProbe unnamed(bus);
    const auto pong = robot_one.ping();
    REQUIRE(pong);
    CHECK(pong->right == 1);  // echo_r1's first: the unnamed echo heard nothing of it
    const auto bare = unnamed.ping();
    REQUIRE(bare);
    CHECK(bare->right == 1);
    CHECK_FALSE(EchoProbe(bus, "r2").ping(0.0, std::chrono::milliseconds(200)));  // no echo serves r2
}

TEST_CASE_METHOD(RobotHostFixture, "[host] robot is every instance's robot, and an instance's own robot key wins") {
    config_text["other"] = "robot = 'r8'";
    REQUIRE(host->install("", test_component("echo_v1")).ok);
    REQUIRE(host->install("other", test_component("echo_v1")).ok);
    CHECK(status("echo")->robot == "r7");
    CHECK(status("other")->robot == "r8");
    CHECK(EchoProbe(bus, "r7").ping());
    CHECK(EchoProbe(bus, "r8").ping());
    CHECK_FALSE(EchoProbe(bus).ping(0.0, std::chrono::milliseconds(200)));
}

TEST_CASE_METHOD(HostFixture, "a robot name that cannot be one makes the instance FAILED with the fix") {
    config_text["dotted"] = "robot = 'r.1'";
    const Result reply = host->install("dotted", test_component("echo_v1"));
    CHECK_FALSE(reply.ok);
    CHECK_THAT(reply.message, Catch::Contains("[dotted]: robot name 'r.1' has a character other than letters"));
    CHECK(state("dotted") == State::Failed);
    config_text["numbered"] = "robot = 7";
    CHECK_THAT(host->install("numbered", test_component("echo_v1")).message,
               Catch::Contains("robot must be a name in quotes, e.g. robot = \"r1\""));
}
