// Bus::set_in_host_delivery(true) on a real UDP multicast bus: a Bus's own subscribers get each
// of its messages once, on the publishing thread, before publish() returns; every other process
// (a plain Bus, as lcm-spy; a raw lcm_t, a process that is not a host; another in-host Bus) gets
// them through LCM as before; the copy LCM loops back is dropped, and only that copy. Runs in a
// network namespace of its own (tests/e2e/in_private_network.sh), as ctest starts it.
//
// Counts are exact. "Nothing more comes" is made sure of with a barrier, never a sleep: once a
// witness Bus has heard every message, the kernel has queued them on every socket of the group
// (it delivers a multicast datagram to all of them in one pass), so a marker a raw publisher sends
// afterwards is read by each Bus after everything it was sent before, echoes included. A Bus that
// has heard the marker has handled all of them.

#include "bus.hpp"

#include <catch2/catch.hpp>

#include <lcm/lcm.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <random>
#include <set>
#include <string>
#include <thread>
#include <vector>

using diddy::runtime::Bus;
using namespace std::chrono_literals;
using SteadyClock = std::chrono::steady_clock;

namespace {

// Inside the test's own network namespace: nobody else is on it. A port of its own anyway.
// A receive buffer of 4 MiB (the kernel's rmem_max here; the default 208 KiB overflows in a
// burst of a few hundred messages, or with one 200 KB message on a busy machine): what a socket
// loses is not what these tests are about. Loss is EchoFilter's expiry, in test_echo_filter.cpp.
constexpr const char* kBusUrl = "udpm://239.255.76.67:7811?ttl=0&recv_buf_size=4194304";
constexpr const char* kBarrierChannel = "TEST_IHD_BARRIER";

struct Received {
    std::string channel;
    std::string bytes;
    std::thread::id thread;
};

// Everything a Bus delivers on some channels, in the order it came, with the thread it came on.
class Recorder {
public:
    Recorder(Bus& bus, std::vector<std::string> channels) : bus_(bus) {
        for (const std::string& channel : channels) {
            ids_.push_back(bus_.subscribe(channel, [this](const std::string& from, const void* data, std::size_t size) {
                std::lock_guard lock(mutex_);
                received_.push_back({from, std::string(static_cast<const char*>(data), size), std::this_thread::get_id()});
                arrived_.notify_all();
            }));
        }
    }
    Recorder(Bus& bus, const std::string& channel) : Recorder(bus, std::vector<std::string>{channel}) {}
    ~Recorder() {
        for (const auto id : ids_) bus_.unsubscribe(id);
    }
    Recorder(const Recorder&) = delete;
    Recorder& operator=(const Recorder&) = delete;

    std::size_t count() const {
        std::lock_guard lock(mutex_);
        return received_.size();
    }
    std::size_t count_on(const std::string& channel) const {
        std::lock_guard lock(mutex_);
        return static_cast<std::size_t>(std::count_if(received_.begin(), received_.end(),
                                                      [&](const Received& r) { return r.channel == channel; }));
    }
    bool contains(const std::string& bytes) const {
        std::lock_guard lock(mutex_);
        return std::any_of(received_.begin(), received_.end(), [&](const Received& r) { return r.bytes == bytes; });
    }
    std::vector<Received> received() const {
        std::lock_guard lock(mutex_);
        return received_;
    }
    std::vector<std::string> bytes() const {
        std::lock_guard lock(mutex_);
        std::vector<std::string> all;
        for (const auto& r : received_) all.push_back(r.bytes);
        return all;
    }
    // Until at least `count` have come; false after `timeout`.
    bool wait_for_count(std::size_t count, std::chrono::milliseconds timeout = 5000ms) const {
        std::unique_lock lock(mutex_);
        return arrived_.wait_for(lock, timeout, [&] { return received_.size() >= count; });
    }
    bool wait_for_bytes(const std::string& bytes, std::chrono::milliseconds timeout) const {
        std::unique_lock lock(mutex_);
        return arrived_.wait_for(lock, timeout, [&] {
            return std::any_of(received_.begin(), received_.end(), [&](const Received& r) { return r.bytes == bytes; });
        });
    }

private:
    Bus& bus_;
    std::vector<Bus::SubscriptionId> ids_;
    mutable std::mutex mutex_;
    mutable std::condition_variable arrived_;
    std::vector<Received> received_;
};

// A process that is not a host: LCM and nothing else. Publishes only (never handles).
class RawLcm {
public:
    RawLcm() : lcm_(lcm_create(kBusUrl)) {
        if (lcm_ == nullptr) throw std::runtime_error("lcm_create failed for " + std::string(kBusUrl));
    }
    ~RawLcm() { lcm_destroy(lcm_); }
    RawLcm(const RawLcm&) = delete;
    RawLcm& operator=(const RawLcm&) = delete;
    int publish(const std::string& channel, const std::string& bytes) {
        return lcm_publish(lcm_, channel.c_str(), bytes.data(), static_cast<unsigned>(bytes.size()));
    }

private:
    lcm_t* lcm_;
};

// A Bus with a recorder on the barrier channel, started.
struct Node {
    explicit Node(bool in_host) {
        bus.set_in_host_delivery(in_host);
        bus.start();
    }
    Bus bus{kBusUrl};
    Recorder barriers{bus, kBarrierChannel};
};

// The raw publisher sends a fresh marker (again every 50 ms, in case one is lost) until every
// node has heard it; false after `timeout`. Also how a test waits for its Buses to have joined
// the group: LCM sets a Bus's receive socket up on its own thread.
bool barrier(RawLcm& raw, const std::vector<Node*>& nodes, std::chrono::milliseconds timeout = 5000ms) {
    static std::atomic<int> next{1};
    const std::string marker = "barrier " + std::to_string(next++);
    const auto deadline = SteadyClock::now() + timeout;
    while (SteadyClock::now() < deadline) {
        raw.publish(kBarrierChannel, marker);
        bool all = true;
        for (Node* node : nodes) {
            if (!node->barriers.wait_for_bytes(marker, 50ms)) all = false;
        }
        if (all) return true;
    }
    return false;
}

// The set-up most cases share: an in-host Bus, a plain Bus that hears it as another process
// would, and a raw publisher for the barriers.
struct HostAndWitness {
    RawLcm raw;
    Node host{true};
    Node witness{false};
    // Both have heard everything sent before (barrier()).
    bool both_heard_all() { return barrier(raw, {&host, &witness}); }
};

std::string message(const std::string& what, int i, std::size_t padding = 40) {
    return what + " " + std::to_string(i) + " " + std::string(padding, static_cast<char>('a' + i % 26));
}

std::string random_bytes(std::size_t size, unsigned seed) {
    std::mt19937 random(seed);
    std::string bytes(size, '\0');
    for (char& c : bytes) c = static_cast<char>(random() & 0xff);
    return bytes;
}

uint64_t malformed_on(const Bus& bus, const std::string& channel) {
    for (const auto& entry : bus.refusals().snapshot()) {
        if (entry.channel == channel) return entry.malformed;
    }
    return 0;
}

// Runs `work` on a thread of its own; a deadlock is reported and ends the program (nothing
// could unwind a thread stuck in a lock, and a Bus stuck in dispatch cannot be destroyed).
void run_or_die(const char* what, std::chrono::milliseconds timeout, std::function<void()> work) {
    auto done = std::make_shared<std::promise<void>>();
    std::future<void> finished = done->get_future();
    std::thread([work = std::move(work), done] {
        try {
            work();
            done->set_value();
        } catch (...) {
            done->set_exception(std::current_exception());
        }
    }).detach();
    if (finished.wait_for(timeout) != std::future_status::ready) {
        std::fprintf(stderr, "DEADLOCK: %s did not finish within %lld ms\n", what,
                     static_cast<long long>(timeout.count()));
        std::fflush(stderr);
        std::_Exit(3);
    }
    finished.get();
}

}  // namespace

TEST_CASE_METHOD(HostAndWitness,
                 "in-host delivery: own subscriber gets each message once in order before publish returns and a plain "
                 "Bus gets each once",
                 "[bus][in_host]") {
    Recorder own(host.bus, "TEST_IHD_BASIC");
    Recorder seen(witness.bus, "TEST_IHD_BASIC");
    REQUIRE(both_heard_all());

    constexpr int N = 200;
    std::vector<std::string> sent;
    bool each_there_on_return = true;
    for (int i = 0; i < N; ++i) {
        sent.push_back(message("basic", i));
        REQUIRE(host.bus.publish("TEST_IHD_BASIC", sent.back().data(), sent.back().size()) == 0);
        if (own.count() != static_cast<std::size_t>(i + 1)) each_there_on_return = false;
    }
    CHECK(each_there_on_return);
    CHECK(own.bytes() == sent);  // all of them, once, in publish order, before LCM was involved
    for (const auto& r : own.received()) CHECK(r.thread == std::this_thread::get_id());

    REQUIRE(seen.wait_for_count(N));
    REQUIRE(both_heard_all());
    CHECK(own.bytes() == sent);   // the echoes were dropped
    CHECK(seen.bytes() == sent);  // the other process: each once, identical bytes, in order
    for (const auto& r : seen.received()) CHECK(r.thread != std::this_thread::get_id());
    CHECK(host.bus.unheard_echoes() == 0);

    // No note is left behind: the same bytes again from a process that is not a host all arrive.
    for (const auto& bytes : sent) REQUIRE(raw.publish("TEST_IHD_BASIC", bytes) == 0);
    REQUIRE(own.wait_for_count(2 * N));
    REQUIRE(seen.wait_for_count(2 * N));
    REQUIRE(both_heard_all());
    CHECK(own.count() == 2 * N);
    CHECK(seen.count() == 2 * N);
}

TEST_CASE("in-host delivery: two in-host Buses publishing the same bytes each get exactly 2N", "[bus][in_host]") {
    RawLcm raw;
    Node first(true);
    Node second(true);
    Node witness(false);
    const std::string channel = "TEST_IHD_SAME";
    Recorder first_got(first.bus, channel);
    Recorder second_got(second.bus, channel);
    Recorder witness_got(witness.bus, channel);
    REQUIRE(barrier(raw, {&first, &second, &witness}));

    constexpr int N = 500;
    const std::string same = message("the same bytes from both", 7);
    std::promise<void> go;
    std::shared_future<void> started = go.get_future().share();
    auto publish_all = [&](Bus& bus) {
        started.wait();
        int failures = 0;
        for (int i = 0; i < N; ++i) failures += bus.publish(channel, same.data(), same.size()) != 0;
        return failures;
    };
    auto a = std::async(std::launch::async, publish_all, std::ref(first.bus));
    auto b = std::async(std::launch::async, publish_all, std::ref(second.bus));
    go.set_value();
    CHECK(a.get() == 0);
    CHECK(b.get() == 0);

    REQUIRE(witness_got.wait_for_count(2 * N));
    REQUIRE(first_got.wait_for_count(2 * N));
    REQUIRE(second_got.wait_for_count(2 * N));
    REQUIRE(barrier(raw, {&first, &second, &witness}));
    CHECK(witness_got.count() == 2 * N);
    CHECK(first_got.count() == 2 * N);
    CHECK(second_got.count() == 2 * N);
    for (const auto& bytes : first_got.bytes()) CHECK(bytes == same);
    for (const auto& bytes : second_got.bytes()) CHECK(bytes == same);
}

TEST_CASE_METHOD(HostAndWitness,
                 "in-host delivery: a raw lcm_t publishing identical bytes is still heard for every copy",
                 "[bus][in_host]") {
    RawLcm other_process;
    const std::string channel = "TEST_IHD_RAW";
    Recorder own(host.bus, channel);
    Recorder witness_got(witness.bus, channel);
    REQUIRE(both_heard_all());

    constexpr int N = 300;
    std::vector<std::string> sent;
    for (int i = 0; i < N; ++i) {
        sent.push_back(message("raw twin", i));
        // Either order: the raw copy before the host's (its copy may then take the note) or after.
        if (i % 2 == 0) {
            REQUIRE(host.bus.publish(channel, sent.back().data(), sent.back().size()) == 0);
            REQUIRE(other_process.publish(channel, sent.back()) == 0);
        } else {
            REQUIRE(other_process.publish(channel, sent.back()) == 0);
            REQUIRE(host.bus.publish(channel, sent.back().data(), sent.back().size()) == 0);
        }
    }
    REQUIRE(witness_got.wait_for_count(2 * N));
    REQUIRE(own.wait_for_count(2 * N));
    REQUIRE(both_heard_all());
    CHECK(witness_got.count() == 2 * N);
    CHECK(own.count() == 2 * N);  // N from itself (in host) + N from the raw publisher
    const auto got = own.bytes();
    for (const auto& bytes : sent) {
        CHECK(std::count(got.begin(), got.end(), bytes) == 2);
    }
    CHECK(host.bus.unheard_echoes() == 0);
}

TEST_CASE_METHOD(HostAndWitness,
                 "in-host delivery: a 200 KB message that LCM fragments is delivered once to each and leaves no note",
                 "[bus][in_host]") {
    const std::string channel = "TEST_IHD_LARGE";
    Recorder own(host.bus, channel);
    Recorder seen(witness.bus, channel);
    REQUIRE(both_heard_all());

    const std::string large = random_bytes(200 * 1024, 42);
    REQUIRE(large.size() < Bus::kMaxMessageBytes);
    REQUIRE(host.bus.publish(channel, large.data(), large.size()) == 0);
    CHECK(own.count() == 1);
    REQUIRE(seen.wait_for_count(1));
    REQUIRE(both_heard_all());
    REQUIRE(own.count() == 1);
    CHECK(own.bytes().front() == large);
    REQUIRE(seen.count() == 1);
    CHECK(seen.bytes().front() == large);
    CHECK(host.bus.unheard_echoes() == 0);
    CHECK(malformed_on(host.bus, channel) == 0);

    // The echo took its note: the same 200 KB from a process that is not a host is delivered.
    REQUIRE(raw.publish(channel, large) == 0);
    REQUIRE(own.wait_for_count(2));
    REQUIRE(seen.wait_for_count(2));
    REQUIRE(both_heard_all());
    CHECK(own.count() == 2);
    CHECK(seen.count() == 2);
    CHECK(own.bytes().back() == large);
    CHECK(host.bus.unheard_echoes() == 0);
}

TEST_CASE_METHOD(HostAndWitness,
                 "in-host delivery: a message larger than kMaxMessageBytes is refused once and its echo is not counted "
                 "again",
                 "[bus][in_host]") {
    const std::string channel = "TEST_IHD_HUGE";
    Recorder own(host.bus, channel);
    Recorder seen(witness.bus, channel);
    REQUIRE(both_heard_all());

    const std::string huge = random_bytes(Bus::kMaxMessageBytes + 1, 7);
    REQUIRE(host.bus.publish(channel, huge.data(), huge.size()) == 0);
    CHECK(own.count() == 0);
    CHECK(malformed_on(host.bus, channel) == 1);
    // The witness Bus refuses it too, when it comes.
    const auto deadline = SteadyClock::now() + 5s;
    while (malformed_on(witness.bus, channel) == 0 && SteadyClock::now() < deadline) std::this_thread::sleep_for(5ms);
    REQUIRE(malformed_on(witness.bus, channel) == 1);
    REQUIRE(both_heard_all());
    CHECK(malformed_on(host.bus, channel) == 1);  // the echo was dropped, not refused a second time
    CHECK(own.count() == 0);
    CHECK(seen.count() == 0);
}

TEST_CASE_METHOD(HostAndWitness,
                 "in-host delivery: a handler that publishes from inside a handler does not deadlock and the nested "
                 "message arrives",
                 "[bus][in_host]") {
    RawLcm other_process;
    const std::string outer_channel = "TEST_IHD_OUTER";
    const std::string inner_channel = "TEST_IHD_INNER";

    std::mutex log_mutex;
    std::vector<std::string> log;  // what happened in the host, in order
    const auto note = [&](std::string what) {
        std::lock_guard lock(log_mutex);
        log.push_back(std::move(what));
    };
    const Bus::SubscriptionId outer = host.bus.subscribe(
        outer_channel, [&](const std::string&, const void* data, std::size_t size) {
            const std::string bytes(static_cast<const char*>(data), size);
            note("outer " + bytes);
            const std::string reply = "inner of " + bytes;
            host.bus.publish(inner_channel, reply.data(), reply.size());
            note("outer done " + bytes);
        });
    Recorder inner(host.bus, inner_channel);
    const Bus::SubscriptionId inner_log = host.bus.subscribe(
        inner_channel, [&](const std::string&, const void* data, std::size_t size) {
            note(std::string(static_cast<const char*>(data), size));
        });
    Recorder wire(witness.bus, std::vector<std::string>{outer_channel, inner_channel});
    REQUIRE(both_heard_all());

    SECTION("published by the host itself: the nested message is there when publish() returns") {
        const std::string first = "request 1";
        int published = -1;
        run_or_die("publish from a handler", 10s,
                   [&] { published = host.bus.publish(outer_channel, first.data(), first.size()); });
        REQUIRE(published == 0);
        REQUIRE(inner.count() == 1);
        CHECK(inner.bytes().front() == "inner of request 1");
        {
            std::lock_guard lock(log_mutex);
            CHECK(log == std::vector<std::string>{"outer request 1", "inner of request 1", "outer done request 1"});
        }
        REQUIRE(wire.wait_for_count(2));
        REQUIRE(both_heard_all());
        CHECK(inner.count() == 1);  // its echo was dropped
        CHECK(wire.count_on(outer_channel) == 1);
        CHECK(wire.count_on(inner_channel) == 1);
    }

    SECTION("published by the host and by another process at once: handlers on both threads publish") {
        constexpr int N = 200;
        run_or_die("publishing from handlers on the publishing and the receive thread", 20s, [&] {
            auto foreign = std::async(std::launch::async, [&] {
                for (int i = 0; i < N; ++i) other_process.publish(outer_channel, message("foreign", i));
            });
            for (int i = 0; i < N; ++i) {
                const std::string bytes = message("own", i);
                host.bus.publish(outer_channel, bytes.data(), bytes.size());
            }
            foreign.get();
        });
        REQUIRE(inner.wait_for_count(2 * N));
        REQUIRE(wire.wait_for_count(4 * N));
        REQUIRE(both_heard_all());
        CHECK(inner.count() == 2 * N);
        CHECK(wire.count_on(outer_channel) == 2 * N);
        CHECK(wire.count_on(inner_channel) == 2 * N);
        for (int i = 0; i < N; ++i) {
            CHECK(inner.contains("inner of " + message("own", i)));
            CHECK(inner.contains("inner of " + message("foreign", i)));
        }
    }
    host.bus.unsubscribe(outer);
    host.bus.unsubscribe(inner_log);
}

// Cause before effect on the wire: publish() sends on LCM before its in-host dispatch, so a
// message a handler publishes in reaction never reaches another process (lcm-logger,
// diddy-dbwriter, an isolated instance's child host) before the message it reacts to. (Found by
// this test: dispatching first sent every reaction ahead of its cause.)
TEST_CASE_METHOD(HostAndWitness,
                 "in-host delivery: another process sees a message before the message a handler published in reaction",
                 "[bus][in_host]") {
    const std::string outer_channel = "TEST_IHD_CAUSE";
    const std::string inner_channel = "TEST_IHD_EFFECT";
    const Bus::SubscriptionId outer = host.bus.subscribe(
        outer_channel, [&](const std::string&, const void* data, std::size_t size) {
            const std::string reply = "effect of " + std::string(static_cast<const char*>(data), size);
            host.bus.publish(inner_channel, reply.data(), reply.size());
        });
    Recorder inner(host.bus, inner_channel);
    Recorder wire(witness.bus, std::vector<std::string>{outer_channel, inner_channel});
    REQUIRE(both_heard_all());

    constexpr int N = 20;
    for (int i = 0; i < N; ++i) {
        const std::string cause = message("cause", i);
        REQUIRE(host.bus.publish(outer_channel, cause.data(), cause.size()) == 0);
    }
    REQUIRE(wire.wait_for_count(2 * N));
    REQUIRE(both_heard_all());
    const auto on_wire = wire.received();
    REQUIRE(on_wire.size() == 2 * N);
    std::vector<std::string> expected;
    std::vector<std::string> seen;
    for (int i = 0; i < N; ++i) {
        expected.push_back(message("cause", i));
        expected.push_back("effect of " + message("cause", i));
    }
    for (const auto& r : on_wire) seen.push_back(r.bytes);
    CHECK(seen == expected);
    CHECK(inner.count() == static_cast<std::size_t>(N));
    host.bus.unsubscribe(outer);
}

// The same, as it happens in a host: the handler only queues the message (as ComponentInstance
// does) and another thread (the component's executor) publishes the reaction. With the dispatch
// first, some 5% of the reactions went out ahead of their cause; now the other thread cannot see
// a message before it was sent.
TEST_CASE_METHOD(HostAndWitness,
                 "in-host delivery: another process sees a message before the reaction another thread published to it",
                 "[bus][in_host]") {
    const std::string cause_channel = "TEST_IHD_QUEUED_CAUSE";
    const std::string effect_channel = "TEST_IHD_QUEUED_EFFECT";
    std::mutex mutex;
    std::condition_variable queued;
    std::deque<std::string> queue;
    bool done = false;
    const Bus::SubscriptionId cause = host.bus.subscribe(
        cause_channel, [&](const std::string&, const void* data, std::size_t size) {
            std::lock_guard lock(mutex);
            queue.emplace_back(static_cast<const char*>(data), size);
            queued.notify_one();
        });
    Recorder effects(host.bus, effect_channel);
    Recorder wire(witness.bus, std::vector<std::string>{cause_channel, effect_channel});
    REQUIRE(both_heard_all());
    std::thread executor([&] {
        std::unique_lock lock(mutex);
        while (true) {
            queued.wait(lock, [&] { return done || !queue.empty(); });
            if (queue.empty()) return;
            const std::string reply = "effect of " + queue.front();
            queue.pop_front();
            lock.unlock();
            host.bus.publish(effect_channel, reply.data(), reply.size());
            lock.lock();
        }
    });

    constexpr int N = 200;
    std::vector<std::string> expected;
    for (int i = 0; i < N; ++i) {
        const std::string bytes = message("queued cause", i);
        expected.push_back(bytes);
        expected.push_back("effect of " + bytes);
        host.bus.publish(cause_channel, bytes.data(), bytes.size());
        REQUIRE(effects.wait_for_count(static_cast<std::size_t>(i + 1)));  // one at a time
    }
    {
        std::lock_guard lock(mutex);
        done = true;
        queued.notify_one();
    }
    executor.join();
    REQUIRE(wire.wait_for_count(2 * N));
    REQUIRE(both_heard_all());
    std::vector<std::string> seen;
    for (const auto& r : wire.received()) seen.push_back(r.bytes);
    int effect_first = 0;  // effects another process saw before their cause
    std::set<std::string> causes_seen;
    for (const auto& bytes : seen) {
        if (bytes.rfind("effect of ", 0) != 0) {
            causes_seen.insert(bytes);
        } else if (causes_seen.count(bytes.substr(10)) == 0) {
            ++effect_first;
        }
    }
    INFO(effect_first << " of " << N << " reactions went on the wire before their cause");
    CHECK(seen == expected);
    host.bus.unsubscribe(cause);
}

TEST_CASE_METHOD(HostAndWitness,
                 "in-host delivery: a burst of 10000 messages from one thread reaches the own subscriber all in order",
                 "[bus][in_host]") {
    const std::string channel = "TEST_IHD_BURST";
    Recorder own(host.bus, channel);
    Recorder witness_got(witness.bus, channel);
    REQUIRE(both_heard_all());

    constexpr int N = 10000;
    std::vector<std::string> sent;
    sent.reserve(N);
    for (int i = 0; i < N; ++i) sent.push_back(message("burst", i, 16));
    const auto began = SteadyClock::now();
    int failures = 0;
    for (const auto& bytes : sent) failures += host.bus.publish(channel, bytes.data(), bytes.size()) != 0;
    const auto took = SteadyClock::now() - began;
    CHECK(failures == 0);
    CHECK(own.bytes() == sent);  // synchronously: all of them, in order, nothing from LCM yet

    // Then every echo that LCM does loop back must be dropped. The witness may lose some of a
    // burst this fast (its socket's buffer), so it is waited for, not required.
    const bool witness_heard_all = witness_got.wait_for_count(N, 3000ms);
    REQUIRE(both_heard_all());
    CHECK(own.bytes() == sent);
    UNSCOPED_INFO("published " << N << " in " << std::chrono::duration_cast<std::chrono::milliseconds>(took).count()
                               << " ms; the witness heard " << witness_got.count() << " ("
                               << (witness_heard_all ? "all" : "not all") << ")");
    CHECK(witness_got.count() <= static_cast<std::size_t>(N));
}

TEST_CASE("in-host delivery off: the own subscriber still gets its messages through LCM exactly once",
          "[bus][in_host]") {
    RawLcm raw;
    Node plain(false);
    REQUIRE_FALSE(plain.bus.in_host_delivery());
    const std::string channel = "TEST_IHD_OFF";
    Recorder own(plain.bus, channel);
    REQUIRE(barrier(raw, {&plain}));

    constexpr int N = 200;
    std::vector<std::string> sent;
    for (int i = 0; i < N; ++i) {
        sent.push_back(message("off", i));
        REQUIRE(plain.bus.publish(channel, sent.back().data(), sent.back().size()) == 0);
    }
    REQUIRE(own.wait_for_count(N));
    REQUIRE(barrier(raw, {&plain}));
    CHECK(own.bytes() == sent);
    for (const auto& r : own.received()) CHECK(r.thread != std::this_thread::get_id());  // LCM's receive thread
    CHECK(plain.bus.unheard_echoes() == 0);
}

TEST_CASE_METHOD(HostAndWitness,
                 "in-host delivery: a message on a channel the Bus did not subscribe to leaves no note",
                 "[bus][in_host]") {
    const std::string channel = "TEST_IHD_LATE";
    Recorder witness_got(witness.bus, channel);
    REQUIRE(both_heard_all());

    const std::string bytes = message("before anyone in the host listened", 1);
    REQUIRE(host.bus.publish(channel, bytes.data(), bytes.size()) == 0);
    REQUIRE(witness_got.wait_for_count(1));
    REQUIRE(both_heard_all());  // its copy has come back and found no subscription

    Recorder own(host.bus, channel);
    REQUIRE(raw.publish(channel, bytes) == 0);  // the same bytes from a process that is not a host
    REQUIRE(own.wait_for_count(1));
    REQUIRE(both_heard_all());
    CHECK(own.count() == 1);
    CHECK(own.bytes().front() == bytes);
    CHECK(witness_got.count() == 2);
}

// A message LCM refuses on the wire (a channel name longer than LCM takes) is counted once, in
// one place: wire_failures() is the wire sender's own count, the one its log line shows. Until
// issue 24 the Bus kept a second counter beside the sender's; a failure counted in both, or
// counted again where publish() returns (0 here), would show here as more than N.
TEST_CASE_METHOD(HostAndWitness, "in-host delivery: each message the wire refuses is counted once", "[bus][in_host]") {
    const std::string refused(LCM_MAX_CHANNEL_NAME_LENGTH + 1, 'R');
    const std::string after = "TEST_IHD_AFTER_REFUSED";
    Recorder witness_got(witness.bus, after);
    REQUIRE(both_heard_all());
    REQUIRE(host.bus.wire_failures() == 0);

    constexpr int N = 5;  // LCM says "channel name too long" on stderr for each
    for (int i = 0; i < N; ++i) {
        const std::string bytes = message("refused", i);
        CHECK(host.bus.publish(refused, bytes.data(), bytes.size()) == 0);  // refused later, on the sender's thread
    }
    // The sender sends in order: once the message after them is on the wire, all N were tried.
    const std::string last = message("after", 0);
    CHECK(host.bus.publish(after, last.data(), last.size()) == 0);
    REQUIRE(witness_got.wait_for_count(1));
    CHECK(host.bus.wire_failures() == static_cast<uint64_t>(N));
}
