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
