// HostClient::discover() on an in-process bus, against fake hosts: a host that misses a list
// request (its socket buffer full, in a lockstep world) is still listed, because the request is
// sent again within the window the others' answers are gathered in.
#include "host_client.hpp"

#include <diddy/channels.hpp>
#include <diddy/host_reply_t.hpp>
#include <diddy/host_request_t.hpp>
#include <diddy/host_status_t.hpp>

#include <catch2/catch.hpp>

#include <atomic>
#include <string>

using diddy::runtime::Bus;

namespace {

// Answers list requests as a host does (its status, then its reply), but not the first
// `deaf_to` it hears.
struct FakeHost {
    FakeHost(Bus& bus, std::string name, int deaf_to) : name(std::move(name)), deaf_to(deaf_to) {
        bus.subscribe<diddy::host_request_t>(diddy::channel::host_request, [this, &bus](const diddy::host_request_t& request) {
            if (request.verb != "list" || (!request.host.empty() && request.host != this->name)) return;
            if (heard++ < this->deaf_to) return;
            diddy::host_status_t status{};
            status.host = this->name;
            bus.publish(diddy::channel::host_status, status);
            diddy::host_reply_t reply{};
            reply.request_id = request.request_id;
            reply.host = this->name;
            reply.ok = true;
            bus.publish(diddy::channel::host_reply, reply);
        });
    }
    std::string name;
    int deaf_to;
    std::atomic<int> heard{0};
};

}  // namespace

TEST_CASE("a host that misses the first list request is listed all the same") {
    Bus bus{"memq://"};
    FakeHost quick(bus, "world", 0);
    FakeHost busy(bus, "dispatch", 1);
    diddy::host_client::HostClient client(bus);
    bus.start();
    const auto found = client.discover("", std::chrono::milliseconds(3000), std::chrono::milliseconds(300));
    CHECK(found.hosts.count("world") == 1);
    CHECK(found.hosts.count("dispatch") == 1);
    CHECK(busy.heard >= 2);
}
