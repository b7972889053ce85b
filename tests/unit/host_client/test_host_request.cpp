#include "host_request.hpp"

#include <catch2/catch.hpp>

#include <atomic>
#include <thread>
#include <vector>

using diddy::host_reply_t;
using diddy::host_request_t;
using diddy::host_client::HostRequester;
using diddy::host_client::list_request;
using Clock = std::chrono::steady_clock;

namespace {

host_reply_t reply_of(int64_t request_id, const std::string& host, const std::string& message = "done") {
    host_reply_t reply{};
    reply.request_id = request_id;
    reply.host = host;
    reply.ok = true;
    reply.message = message;
    return reply;
}

// Publishes into a list; the clock is a counter, so each request's utime is known.
struct Sent {
    std::vector<host_request_t> requests;
    int64_t utime = 1000;
    HostRequester requester{[this](const host_request_t& request) { requests.push_back(request); },
                            [this] { return utime; }};
};

const auto kPast = Clock::time_point{};  // a deadline gone: wait() only looks at what is there

}  // namespace

TEST_CASE("a host request carries every field, its id and the owner's clock") {
    Sent sent;
    const int64_t id = sent.requester.send({"sim", "install", "mag_b", "/c/magnetometer.so", true});
    REQUIRE(sent.requests.size() == 1);
    const host_request_t& request = sent.requests[0];
    CHECK(request.request_id == id);
    CHECK(request.utime == 1000);
    CHECK(request.host == "sim");
    CHECK(request.verb == "install");
    CHECK(request.component == "mag_b");
    CHECK(request.path == "/c/magnetometer.so");
    CHECK(request.isolated);
    CHECK(sent.requester.send(list_request("sim")) != id);  // a fresh id each time
    CHECK_FALSE(sent.requests[1].isolated);
}

TEST_CASE("a reply to an awaited request is kept, another client's is not") {
    Sent sent;
    const int64_t id = sent.requester.send({"sim", "stop", "robot", "", false});
    CHECK_FALSE(sent.requester.on_reply(reply_of(id + 1, "sim")));
    CHECK(sent.requester.on_reply(reply_of(id, "sim", "stopped")));
    const auto reply = sent.requester.wait(id, "sim", kPast);
    REQUIRE(reply);
    CHECK(reply->message == "stopped");
    CHECK_FALSE(sent.requester.on_reply(reply_of(id, "sim")));  // wait() forgot the id
}

TEST_CASE("a reply that comes while the request is being published is kept") {
    // On a bus that delivers at once (in-host delivery), the reply can beat publish's return.
    int64_t utime = 0;
    HostRequester* self = nullptr;
    HostRequester requester([&](const host_request_t& request) { self->on_reply(reply_of(request.request_id, request.host)); },
                            [&] { return utime; });
    self = &requester;
    const int64_t id = requester.send({"sim", "reload", "robot", "", false});
    CHECK(requester.wait(id, "sim", kPast));
}

TEST_CASE("waiting for one host ignores the other hosts' replies to the same id") {
    Sent sent;
    const int64_t id = sent.requester.send({"pi", "start", "robot", "", false});
    sent.requester.on_reply(reply_of(id, "sim"));
    CHECK_FALSE(sent.requester.wait(id, "pi", kPast));
}

TEST_CASE("waiting for any host takes whichever answered") {
    Sent sent;
    const int64_t id = sent.requester.send(list_request());
    sent.requester.on_reply(reply_of(id, "sim"));
    const auto reply = sent.requester.wait(id, "", kPast);
    REQUIRE(reply);
    CHECK(reply->host == "sim");
}

TEST_CASE("take gives each host's first reply and forgets the id") {
    Sent sent;
    const int64_t id = sent.requester.send(list_request());
    sent.requester.resend(id, list_request());
    REQUIRE(sent.requests.size() == 2);
    CHECK(sent.requests[1].request_id == id);
    sent.requester.on_reply(reply_of(id, "sim", "first"));
    sent.requester.on_reply(reply_of(id, "sim", "again"));
    sent.requester.on_reply(reply_of(id, "pi"));
    const auto replies = sent.requester.take(id);
    REQUIRE(replies.size() == 2);
    CHECK(replies.at("sim").message == "first");
    CHECK(sent.requester.take(id).empty());
}

TEST_CASE("an unawaited request is sent but its replies are left to the caller") {
    Sent sent;
    const int64_t id = sent.requester.send_unawaited({"sim", "stop", "command_log", "", false});
    REQUIRE(sent.requests.size() == 1);
    CHECK(sent.requests[0].request_id == id);
    CHECK_FALSE(sent.requester.on_reply(reply_of(id, "sim")));
}

TEST_CASE("abandon_all ends a wait at once and every later one") {
    Sent sent;
    const int64_t id = sent.requester.send({"sim", "stop", "robot", "", false});
    std::optional<host_reply_t> reply = reply_of(0, "not yet");
    std::thread waiter([&] { reply = sent.requester.wait(id, "sim", Clock::now() + std::chrono::hours(1)); });
    sent.requester.abandon_all();
    waiter.join();
    CHECK_FALSE(reply);
    const int64_t later = sent.requester.send({"sim", "start", "robot", "", false});
    CHECK_FALSE(sent.requester.wait(later, "sim", Clock::now() + std::chrono::hours(1)));
}

TEST_CASE("wait_for_answer also ends when the owner's condition holds and it wakes the requester") {
    Sent sent;
    const int64_t id = sent.requester.send(list_request());
    std::atomic<bool> writer_heard = false;
    bool answered = false;
    std::thread waiter([&] {
        answered = sent.requester.wait_for_answer(id, Clock::now() + std::chrono::hours(1), [&] { return writer_heard.load(); });
    });
    writer_heard = true;
    sent.requester.wake();
    waiter.join();
    CHECK(answered);
    CHECK_FALSE(sent.requester.wait_for_answer(id, kPast));  // no host answered
    sent.requester.on_reply(reply_of(id, "sim"));
    CHECK(sent.requester.wait_for_answer(id, kPast));
}
