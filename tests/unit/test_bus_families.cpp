// A family subscription (Bus::subscribe_family) hears a base and its robots' channels, and a
// message reaches each handler once, also where an exact and a family subscription overlap:
// LCM calls back once for every subscription a message matches, so the bus must not have two.
#include "bus.hpp"

#include <catch2/catch.hpp>

#include <chrono>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

using diddy::runtime::Bus;

namespace {

struct Heard {
    std::mutex mutex;
    std::map<std::string, std::vector<std::string>> by_handler;  // handler -> channels, in order

    Bus::Handler handler(const std::string& name) {
        return [this, name](const std::string& channel, const void*, std::size_t) {
            std::lock_guard lock(mutex);
            by_handler[name].push_back(channel);
        };
    }
    std::size_t total() {
        std::lock_guard lock(mutex);
        std::size_t count = 0;
        for (const auto& [name, channels] : by_handler) count += channels.size();
        return count;
    }
};

const std::vector<std::string> kPublished{"DIDDY_MEASUREMENT", "DIDDY_MEASUREMENT/r1", "DIDDY_MEASUREMENT/r2",
                                          "DIDDY_MEASUREMENT_X", "DIDDY_MEASUREMENT/not.a.robot", "OTHER/r1",
                                          "DIDDY_MEASUREMENT/r1"};

void subscribe_all(Bus& bus, Heard& heard) {
    bus.subscribe("DIDDY_MEASUREMENT/r1", heard.handler("exact r1"));
    bus.subscribe_family("DIDDY_MEASUREMENT", heard.handler("family"));
    bus.subscribe("DIDDY_MEASUREMENT", heard.handler("exact base"));
}

void check(Heard& heard) {
    CHECK(heard.by_handler["exact r1"] == std::vector<std::string>{"DIDDY_MEASUREMENT/r1", "DIDDY_MEASUREMENT/r1"});
    CHECK(heard.by_handler["exact base"] == std::vector<std::string>{"DIDDY_MEASUREMENT"});
    CHECK(heard.by_handler["family"] == std::vector<std::string>{"DIDDY_MEASUREMENT", "DIDDY_MEASUREMENT/r1",
                                                                 "DIDDY_MEASUREMENT/r2", "DIDDY_MEASUREMENT/r1"});
}

}  // namespace

TEST_CASE("through LCM, a family hears its base and its robots' channels, each message once") {
    Bus bus{"memq://"};
    Heard heard;
    subscribe_all(bus, heard);
    bus.start();
    for (const auto& channel : kPublished) REQUIRE(bus.publish(channel, "x", 1) == 0);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (heard.total() < 7 && std::chrono::steady_clock::now() < deadline) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));  // a copy too many would come now
    bus.stop();
    check(heard);
}

TEST_CASE("in the host, a family hears the same, and unsubscribing it stops it") {
    Bus bus{"memq://"};
    bus.keep_in_host([](const std::string&, const void*, std::size_t) {});
    Heard heard;
    subscribe_all(bus, heard);
    for (const auto& channel : kPublished) bus.publish(channel, "x", 1);
    check(heard);

    Heard later;
    const Bus::SubscriptionId id = bus.subscribe_family("DIDDY_MEASUREMENT", later.handler("family"));
    bus.publish("DIDDY_MEASUREMENT/r3", "x", 1);
    bus.unsubscribe(id);
    bus.publish("DIDDY_MEASUREMENT/r4", "x", 1);
    CHECK(later.by_handler["family"] == std::vector<std::string>{"DIDDY_MEASUREMENT/r3"});
}
