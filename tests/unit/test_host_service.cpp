#include "bus_probe.hpp"
#include "host_service.hpp"

#include <diddy/channels.hpp>

#include <diddy/command_t.hpp>
#include <diddy/host_reply_t.hpp>
#include <diddy/host_request_t.hpp>
#include <diddy/host_status_t.hpp>

#include <catch2/catch.hpp>

#include <condition_variable>
#include <mutex>

using namespace diddy::host;
using diddy::runtime::Bus;
using diddy::test::EchoProbe;
namespace channel = diddy::channel;
using diddy::test::ScratchDirectory;
using diddy::test::test_component;

namespace {

// A HostService on an in-process bus, and a requester that waits for replies.
struct ServiceFixture {
    ScratchDirectory scratch;
    Bus bus{"memq://"};
    std::unique_ptr<HostService> service;
    std::mutex mutex;
    std::condition_variable changed;
    std::map<int64_t, diddy::host_reply_t> replies;
    std::vector<diddy::host_status_t> statuses;
    int64_t next_id = 1;

    ServiceFixture() {
        HostServiceSettings settings;
        settings.name = "svc";
        settings.heartbeat = std::chrono::milliseconds(100);
        settings.components.private_directory = scratch.path();
        settings.components.directories = ComponentDirectories({TEST_COMPONENT_DIR});
        service = std::make_unique<HostService>(bus, settings);
        bus.subscribe(channel::host_reply, [this](const std::string&, const void* data, std::size_t size) {
            diddy::host_reply_t reply;
            if (reply.decode(data, 0, static_cast<int>(size)) < 0) return;
            std::lock_guard lock(mutex);
            replies[reply.request_id] = reply;
            changed.notify_all();
        });
        bus.subscribe(channel::host_status, [this](const std::string&, const void* data, std::size_t size) {
            diddy::host_status_t status{};
            if (status.decode(data, 0, static_cast<int>(size)) < 0) return;
            std::lock_guard lock(mutex);
            statuses.push_back(status);
            changed.notify_all();
        });
        bus.start();
    }
    ~ServiceFixture() {
        service.reset();
        bus.stop();  // no delivery may reach the members below once they are gone
    }

    std::optional<diddy::host_reply_t> request(const std::string& verb, const std::string& component = "",
                                               const std::string& path = "", const std::string& host = "") {
        diddy::host_request_t request{};
        request.request_id = next_id++;
        request.host = host;
        request.verb = verb;
        request.component = component;
        request.path = path;
        bus.publish(channel::host_request, request);
        std::unique_lock lock(mutex);
        if (!changed.wait_for(lock, std::chrono::seconds(3), [&] { return replies.count(request.request_id) > 0; }))
            return std::nullopt;
        return replies[request.request_id];
    }
};

}  // namespace

TEST_CASE_METHOD(ServiceFixture, "install then stop then start then reload then uninstall over the bus") {
    auto installed = request("install", "", test_component("echo_v1").string());
    REQUIRE(installed);
    CHECK(installed->ok);
    CHECK(installed->host == "svc");
    for (const char* verb : {"stop", "start", "reload", "uninstall"}) {
        auto reply = request(verb, "echo");
        REQUIRE(reply);
        INFO(verb << ": " << reply->message);
        CHECK(reply->ok);
    }
}

TEST_CASE_METHOD(ServiceFixture, "an unknown verb or component is refused with what to do instead") {
    auto verb = request("frobnicate", "echo");
    REQUIRE(verb);
    CHECK_FALSE(verb->ok);
    CHECK_THAT(verb->message, Catch::Contains("unknown verb 'frobnicate'") &&
                                  Catch::Contains("list, install, start, stop, reload, isolate, uninstall"));
    auto component = request("stop", "ghost");
    REQUIRE(component);
    CHECK_FALSE(component->ok);
    CHECK_THAT(component->message, Catch::Contains("no component named 'ghost'"));
}

TEST_CASE_METHOD(ServiceFixture, "a resend of a request is answered with its first result, not performed again") {
    REQUIRE(request("install", "", test_component("echo_v1").string())->ok);
    REQUIRE(request("stop", "echo")->ok);
    --next_id;  // the stop again, with its id: a resend, as diddy-ctl sends one when no answer came
    {
        std::lock_guard lock(mutex);
        replies.erase(next_id);
    }
    const auto resent = request("stop", "echo");
    REQUIRE(resent);
    CHECK(resent->ok);  // performed again, the stop of a stopped component would be refused
    const auto fresh = request("stop", "echo");  // a new id: performed, and refused
    REQUIRE(fresh);
    CHECK_FALSE(fresh->ok);
}

TEST_CASE_METHOD(ServiceFixture, "a request for another host is left to that host") {
    diddy::host_request_t other{};
    other.request_id = 999;
    other.host = "someone-else";
    other.verb = "list";
    bus.publish(channel::host_request, other);
    auto mine = request("list");  // answered after the one above would have been
    REQUIRE(mine);
    std::lock_guard lock(mutex);
    CHECK(replies.count(999) == 0);
}

TEST_CASE_METHOD(ServiceFixture, "malformed and truncated packets are dropped: the host keeps answering") {
    REQUIRE(request("install", "", test_component("echo_v1").string())->ok);
    diddy::host_request_t valid{};
    valid.verb = "list";
    std::string encoded(static_cast<std::size_t>(valid.getEncodedSize()), '\0');
    valid.encode(encoded.data(), 0, static_cast<int>(encoded.size()));

    EchoProbe probe(bus);
    probe.send_raw(channel::host_request, "garbage that is no LCM message");
    probe.send_raw(channel::host_request, encoded.substr(0, encoded.size() / 2));  // truncated
    probe.send_raw(channel::host_request, "");
    probe.send_raw("TEST_PING", "\x01\x02\x03");  // to the component
    auto reply = request("list");
    REQUIRE(reply);
    CHECK(reply->ok);
    const auto refused = bus.refusals().snapshot();
    REQUIRE(refused.size() == 1);
    CHECK(refused.front().channel == channel::host_request);
    CHECK(refused.front().malformed == 3);
    auto pong = probe.ping();
    REQUIRE(pong);
    CHECK(pong->right == 1);  // the bad ping was not counted as one
}

TEST_CASE_METHOD(ServiceFixture, "the status is published on every change and as a heartbeat") {
    REQUIRE(request("install", "", test_component("echo_v1").string())->ok);
    std::unique_lock lock(mutex);
    const auto seen = statuses.size();
    // Two more with a heartbeat of 100 ms; the 10 s only bound a hang.
    CHECK(changed.wait_for(lock, std::chrono::seconds(10), [&] { return statuses.size() >= seen + 2; }));
    const auto& last = statuses.back();
    CHECK(last.host == "svc");
    REQUIRE(last.n_components == 1);
    CHECK(last.components[0].name == "echo");
    CHECK(last.components[0].state == int{diddy::component_status_t::ACTIVE});
    CHECK_THAT(last.components[0].path, Catch::EndsWith("echo_v1.so"));
}

TEST_CASE_METHOD(ServiceFixture, "a problem a component reports shows in its status until it clears it") {
    REQUIRE(request("install", "", test_component("echo_v1").string())->ok);
    EchoProbe probe(bus);
    // Whether a status with this error arrives (one comes every 100 ms; the 10 s only bound a hang).
    auto status_shows = [&](const std::string& error) {
        std::unique_lock lock(mutex);
        return changed.wait_for(lock, std::chrono::seconds(10),
                                [&] { return statuses.back().components.at(0).problem == error; });
    };
    REQUIRE(probe.ping(0.0, std::chrono::milliseconds(2000), diddy::command_t::CANCEL));
    CHECK(status_shows("asked to worry"));
    std::unique_lock lock(mutex);
    CHECK(statuses.back().components.at(0).state == int{diddy::component_status_t::ACTIVE});
    lock.unlock();
    REQUIRE(probe.ping(0.0, std::chrono::milliseconds(2000), diddy::command_t::APPEND));
    CHECK(status_shows(""));
}
