// Replies an HTTP thread waits for while the bus delivers them.

#include "pending_replies.hpp"

#include <catch2/catch.hpp>

#include <atomic>
#include <string>
#include <thread>

using namespace diddy::panel;
using namespace std::chrono_literals;

TEST_CASE("pending replies: the first reply with the id, also one that came before the wait", "[replies]") {
    PendingReplies<std::string> replies;
    replies.expect(1);
    replies.expect(2);
    replies.deliver(1, "first");
    replies.deliver(1, "second answer: ignored");
    replies.deliver(3, "another requester's: ignored");
    CHECK(replies.wait(1, 10ms) == std::optional<std::string>("first"));
    std::thread bus([&] {
        std::this_thread::sleep_for(20ms);
        replies.deliver(2, "later");
    });
    CHECK(replies.wait(2, 5s) == std::optional<std::string>("later"));
    bus.join();
    replies.expect(3);
    CHECK_FALSE(replies.wait(3, 10ms).has_value());  // timed out
}

TEST_CASE("pending replies: abandoning wakes every waiter at once", "[replies]") {
    PendingReplies<std::string> replies;
    replies.expect(7);
    const auto start = std::chrono::steady_clock::now();
    std::thread stopper([&] {
        std::this_thread::sleep_for(20ms);
        replies.abandon_all();
    });
    CHECK_FALSE(replies.wait(7, 30s).has_value());
    CHECK(std::chrono::steady_clock::now() - start < 10s);
    stopper.join();
}

TEST_CASE("pending replies: resent every period until the reply, then no more", "[replies]") {
    PendingReplies<std::string> replies;
    replies.expect(9);
    std::atomic<int> sent{0};
    const auto reply = replies.wait(9, 5s, 10ms, [&] {
        if (++sent == 3) replies.deliver(9, "answered the third");
    });
    CHECK(reply == std::optional<std::string>("answered the third"));
    CHECK(sent == 3);

    replies.expect(10);
    int resent = 0;
    CHECK_FALSE(replies.wait(10, 55ms, 20ms, [&] { ++resent; }).has_value());  // nobody answers
    CHECK(resent >= 1);  // at 20 and 40 ms (fewer on a busy machine), none after the timeout
    CHECK(resent <= 2);
}
