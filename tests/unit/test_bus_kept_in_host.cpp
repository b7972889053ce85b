#include "bus.hpp"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

using diddy::runtime::Bus;

TEST_CASE("a bus kept in the host records each message, then hands it to its subscribers, and never to LCM") {
    Bus bus{"memq://"};
    std::vector<std::string> seen;  // in the order things happened
    bus.keep_in_host([&seen](const std::string& channel, const void* data, std::size_t size) {
        seen.push_back("recorded " + channel + " " + std::string(static_cast<const char*>(data), size));
    });
    CHECK(bus.kept_in_host());
    bus.subscribe("A", [&](const std::string& channel, const void* data, std::size_t size) {
        seen.push_back("delivered " + channel + " " + std::string(static_cast<const char*>(data), size));
        bus.publish("B", "reply", 5);  // published in reaction: recorded after its cause
    });
    bus.subscribe("B", [&](const std::string& channel, const void*, std::size_t) { seen.push_back("delivered " + channel); });
    // Had it gone to LCM, memq:// would hand it back to the receive thread, and the echo
    // filter is not in this path: it would be delivered twice. (The e2e test batch_run shows
    // that nothing reaches a multicast bus.)
    bus.start();
    CHECK(bus.publish("A", "hello", 5) == 0);
    bus.stop();  // the receive thread handled whatever LCM had
    CHECK(seen == std::vector<std::string>{"recorded A hello", "delivered A hello", "recorded B reply", "delivered B"});
}

// The bus finds a channel's handlers in a hash table: a handler that subscribes while it is
// called (here to a hundred new channels, which makes the table grow and rehash) must leave the
// channel's handlers being called, in order, and the new handlers get the next messages.
TEST_CASE("a handler may subscribe while it is called, to its own channel and to many new ones") {
    Bus bus{"memq://"};
    bus.keep_in_host([](const std::string&, const void*, std::size_t) {});
    std::vector<std::string> seen;
    bool subscribed = false;
    bus.subscribe("A", [&](const std::string&, const void*, std::size_t) {
        seen.push_back("first");
        if (subscribed) return;
        subscribed = true;
        for (int i = 0; i < 100; ++i) {
            bus.subscribe("NEW_" + std::to_string(i), [&seen, i](const std::string&, const void*, std::size_t) {
                seen.push_back("new " + std::to_string(i));
            });
        }
        bus.subscribe("A", [&](const std::string&, const void*, std::size_t) { seen.push_back("added"); });
    });
    bus.subscribe("A", [&](const std::string&, const void*, std::size_t) { seen.push_back("second"); });
    bus.publish("A", "x", 1);
    // The handler added during the call comes after the ones before it; std::map's iteration
    // reaches it in the same call (it is after the one running).
    CHECK(seen == std::vector<std::string>{"first", "second", "added"});
    seen.clear();
    bus.publish("NEW_99", "x", 1);
    bus.publish("A", "x", 1);
    CHECK(seen == std::vector<std::string>{"new 99", "first", "second", "added"});
}
