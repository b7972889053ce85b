// EchoFilter on its own: what it takes for an echo, what it lets through, and when its notes
// expire (a clock the test turns by hand). The Bus-level behaviour, with real LCM, is in
// in_host_delivery/test_in_host_delivery.cpp.

#include "echo_filter.hpp"

#include <catch2/catch.hpp>

#include <chrono>
#include <memory>
#include <string>

using diddy::runtime::EchoFilter;
using namespace std::chrono_literals;

namespace {

// A clock that moves only when the test says so.
struct HandClock {
    std::shared_ptr<EchoFilter::TimePoint> now = std::make_shared<EchoFilter::TimePoint>(std::chrono::steady_clock::now());
    EchoFilter::Now function() const {
        return [now = now] { return *now; };
    }
    void advance(std::chrono::steady_clock::duration by) { *now += by; }
};

void sent(EchoFilter& filter, const std::string& channel, const std::string& bytes) {
    filter.sent(channel, bytes.data(), bytes.size());
}

bool is_echo(EchoFilter& filter, const std::string& channel, const std::string& bytes) {
    return filter.is_echo(channel, bytes.data(), bytes.size());
}

}  // namespace

TEST_CASE("echo filter: the copy of a sent message is an echo exactly once", "[echo_filter]") {
    HandClock clock;
    EchoFilter filter(100ms, clock.function());
    sent(filter, "POSE", "message one");
    CHECK(filter.pending() == 1);
    CHECK(is_echo(filter, "POSE", "message one"));
    CHECK(filter.pending() == 0);
    // The second copy is someone else's message with the same bytes.
    CHECK_FALSE(is_echo(filter, "POSE", "message one"));
    CHECK(filter.unheard() == 0);
}

TEST_CASE("echo filter: nothing is an echo before anything was sent", "[echo_filter]") {
    HandClock clock;
    EchoFilter filter(100ms, clock.function());
    CHECK_FALSE(is_echo(filter, "POSE", "message one"));
    CHECK_FALSE(is_echo(filter, "POSE", ""));
    CHECK(filter.pending() == 0);
    CHECK(filter.unheard() == 0);
}

TEST_CASE("echo filter: a different message of the same size or on another channel is not an echo", "[echo_filter]") {
    HandClock clock;
    EchoFilter filter(100ms, clock.function());
    const std::string mine = "abcdefgh";
    const std::string other = "abcdefgX";  // same size, one byte different
    REQUIRE(mine.size() == other.size());
    sent(filter, "POSE", mine);

    CHECK_FALSE(is_echo(filter, "POSE", other));
    CHECK_FALSE(is_echo(filter, "TWIST", mine));
    CHECK_FALSE(is_echo(filter, "POSE", mine.substr(0, 7)));  // a prefix
    CHECK_FALSE(is_echo(filter, "POSE", mine + '\0'));        // one byte longer
    CHECK(filter.pending() == 1);                            // none of them took the note
    CHECK(is_echo(filter, "POSE", mine));
    CHECK(filter.pending() == 0);
}

TEST_CASE("echo filter: copies that come back out of order are each an echo once", "[echo_filter]") {
    HandClock clock;
    EchoFilter filter(100ms, clock.function());
    sent(filter, "POSE", "first");
    sent(filter, "POSE", "second");
    sent(filter, "POSE", "third");
    sent(filter, "TWIST", "first");  // the same bytes on another channel: its own note

    CHECK(is_echo(filter, "POSE", "third"));
    CHECK(is_echo(filter, "POSE", "first"));
    CHECK(filter.pending() == 2);
    CHECK(is_echo(filter, "POSE", "second"));
    CHECK_FALSE(is_echo(filter, "POSE", "first"));
    CHECK_FALSE(is_echo(filter, "POSE", "second"));
    CHECK_FALSE(is_echo(filter, "POSE", "third"));
    CHECK(filter.pending() == 1);
    CHECK(is_echo(filter, "TWIST", "first"));
    CHECK(filter.pending() == 0);
    CHECK(filter.unheard() == 0);
}

TEST_CASE("echo filter: the same bytes sent twice are two echoes and a third copy is not", "[echo_filter]") {
    HandClock clock;
    EchoFilter filter(100ms, clock.function());
    sent(filter, "POSE", "same");
    sent(filter, "POSE", "same");
    CHECK(filter.pending() == 2);
    CHECK(is_echo(filter, "POSE", "same"));
    CHECK(is_echo(filter, "POSE", "same"));
    CHECK_FALSE(is_echo(filter, "POSE", "same"));
    CHECK(filter.pending() == 0);
}

TEST_CASE("echo filter: an empty message is an echo like any other", "[echo_filter]") {
    HandClock clock;
    EchoFilter filter(100ms, clock.function());
    sent(filter, "POSE", "");
    CHECK_FALSE(is_echo(filter, "POSE", std::string(1, '\0')));
    CHECK(is_echo(filter, "POSE", ""));
    CHECK_FALSE(is_echo(filter, "POSE", ""));
}

TEST_CASE("echo filter: a note that outlives its window is counted unheard and an identical message then goes through",
          "[echo_filter]") {
    HandClock clock;
    EchoFilter filter(100ms, clock.function());
    sent(filter, "POSE", "lost on the way");

    SECTION("at the window's end it is still an echo") {
        clock.advance(100ms);
        CHECK(is_echo(filter, "POSE", "lost on the way"));
        CHECK(filter.unheard() == 0);
    }
    SECTION("past it the note is gone and counted") {
        clock.advance(100ms + 1ns);
        // Another process's message with the very same bytes: delivered, not dropped.
        CHECK_FALSE(is_echo(filter, "POSE", "lost on the way"));
        CHECK(filter.unheard() == 1);
        CHECK(filter.pending() == 0);
        CHECK_FALSE(is_echo(filter, "POSE", "lost on the way"));
        CHECK(filter.unheard() == 1);  // counted once
    }
    SECTION("a later send on the channel expires it too") {
        clock.advance(150ms);
        sent(filter, "POSE", "the next one");
        CHECK(filter.unheard() == 1);
        CHECK(filter.pending() == 1);
        CHECK_FALSE(is_echo(filter, "POSE", "lost on the way"));
        CHECK(is_echo(filter, "POSE", "the next one"));
    }
}

TEST_CASE("echo filter: only the notes older than the window expire", "[echo_filter]") {
    HandClock clock;
    EchoFilter filter(100ms, clock.function());
    sent(filter, "POSE", "old");
    clock.advance(60ms);
    sent(filter, "POSE", "young");
    clock.advance(60ms);  // "old" is 120 ms old, "young" 60 ms
    CHECK(is_echo(filter, "POSE", "young"));
    CHECK(filter.unheard() == 1);
    CHECK_FALSE(is_echo(filter, "POSE", "old"));
    CHECK(filter.pending() == 0);
}

TEST_CASE("echo filter: the per-channel cap pushes out the oldest note and counts it", "[echo_filter]") {
    HandClock clock;
    EchoFilter filter(1h, clock.function());
    const std::size_t cap = EchoFilter::kMaxPendingPerChannel;
    for (std::size_t i = 0; i < cap; ++i) sent(filter, "BURST", "message " + std::to_string(i));
    sent(filter, "OTHER", "message 0");  // another channel: counts toward its own cap only
    CHECK(filter.pending() == cap + 1);
    CHECK(filter.unheard() == 0);

    sent(filter, "BURST", "message " + std::to_string(cap));
    CHECK(filter.unheard() == 1);
    CHECK(filter.pending() == cap + 1);
    CHECK_FALSE(is_echo(filter, "BURST", "message 0"));  // the oldest went
    CHECK(is_echo(filter, "BURST", "message 1"));
    CHECK(is_echo(filter, "BURST", "message " + std::to_string(cap)));
    CHECK(is_echo(filter, "OTHER", "message 0"));
    CHECK(filter.pending() == cap - 2);
    CHECK(filter.unheard() == 1);
}

// A lost echo on a channel that then goes quiet is counted too: unheard() and pending()
// expire every channel's notes by now, not only those of a channel touched again.
TEST_CASE("echo filter: a note past its window is counted unheard even when its channel goes quiet",
          "[echo_filter]") {
    HandClock clock;
    EchoFilter filter(100ms, clock.function());
    sent(filter, "QUIET", "lost on the way");
    clock.advance(1s);
    CHECK(filter.unheard() == 1);
    CHECK(filter.pending() == 0);
}
