// bus-fuzzer's packets (tests/tools) are what its kinds promise: the hostile ones are refused,
// the valid-but-extreme ones are well-formed, and nothing it makes for DIDDY_HOST_REQUEST
// could stop, reload, uninstall, start or install a component with a real name.
#include "bus_contract.hpp"

#include "diddy/wire_check.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace bus_fuzzer;

namespace {

constexpr int packets_per_kind = 200;
const Settings settings{"/tmp/bus-fuzzer.fifo"};

// Every packet of `kind` for every channel's type, with the channel's type as a checker.
template <class Check>
int for_every_packet(Kind kind, Check&& check) {
    int made = 0;
    for (const ChannelContract& channel : bus_contract()) {
        Random random(42);
        for (int i = 0; i < packets_per_kind; ++i) {
            const Made packet = channel.make(kind, random, settings);
            if (!packet.not_applicable.empty()) {
                break;
            }
            check(channel, packet.bytes);
            ++made;
        }
    }
    return made;
}

// diddy::wire::well_formed for the type the channel carries.
bool well_formed_for(const ChannelContract& channel, const Bytes& bytes, std::string* why = nullptr) {
    bool result = false;
    test::wire::for_each_type([&](auto none) {
        using T = decltype(none);
        if (std::string(T::getTypeName()) == channel.type) {
            result = diddy::wire::well_formed<T>(bytes.data(), bytes.size(), why);
        }
    });
    return result;
}

}  // namespace

TEST_CASE("bus-fuzzer: every channel of the contract names a type the tests know", "[wire][bus-fuzzer]") {
    CHECK(bus_contract().size() == 32);
    for (const ChannelContract& channel : bus_contract()) {
        bool known = false;
        test::wire::for_each_type([&](auto none) { known |= std::string(decltype(none)::getTypeName()) == channel.type; });
        CHECK(known);
    }
}

TEST_CASE("bus-fuzzer: lying counts and lying strings are refused, naming what lies", "[wire][bus-fuzzer]") {
    for (const Kind kind : {Kind::lying_counts, Kind::lying_strings}) {
        const int made = for_every_packet(kind, [](const ChannelContract& channel, const Bytes& bytes) {
            std::string why;
            CHECK_FALSE(well_formed_for(channel, bytes, &why));
            CHECK((why.find(": count ") != std::string::npos || why.find(": string length ") != std::string::npos));
        });
        CHECK(made > packets_per_kind);
    }
}

TEST_CASE("bus-fuzzer: a fingerprint and random bytes are 9 to 80 bytes, well-formed only by chance", "[wire][bus-fuzzer]") {
    int well_formed = 0;
    const int made = for_every_packet(Kind::fingerprint_tail, [&](const ChannelContract& channel, const Bytes& bytes) {
        CHECK(bytes.size() >= 9);
        CHECK(bytes.size() <= 80);
        well_formed += well_formed_for(channel, bytes);
    });
    // A type of numbers only (engine_power_t, ...) is any bytes of its exact size.
    CHECK(well_formed < made / 20);
}

TEST_CASE("bus-fuzzer: extreme values, long strings, bad names and impossible gotos are well-formed", "[wire][bus-fuzzer]") {
    for (const Kind kind : {Kind::extreme_values, Kind::long_strings, Kind::bad_names, Kind::impossible_gotos}) {
        const int made = for_every_packet(kind, [](const ChannelContract& channel, const Bytes& bytes) {
            std::string why;
            CHECK(well_formed_for(channel, bytes, &why));
            CHECK(why.empty());
        });
        CHECK(made >= packets_per_kind);
    }
}

TEST_CASE("bus-fuzzer: long strings are 100 kB, some with NULs or invalid UTF-8 inside", "[wire][bus-fuzzer]") {
    Random random(42);
    int with_nul = 0;
    int with_invalid_utf8 = 0;
    for (int i = 0; i < 40; ++i) {
        const Bytes bytes = long_strings<diddy::battery_t>(random).bytes;
        diddy::battery_t battery{};
        REQUIRE(diddy::wire::decode(bytes.data(), bytes.size(), battery));
        CHECK(battery.source.size() == long_string_size);  // battery_t has one string
        with_nul += battery.source.find('\0') != std::string::npos;
        with_invalid_utf8 += battery.source.find('\xff') != std::string::npos;
    }
    CHECK(with_nul > 0);
    CHECK(with_invalid_utf8 > 0);
}

TEST_CASE("bus-fuzzer: extreme values to the hosts only ask for a list", "[wire][bus-fuzzer]") {
    Random random(42);
    int non_finite = 0;
    for (int i = 0; i < packets_per_kind; ++i) {
        const Bytes bytes = extreme_values<diddy::host_request_t>(random).bytes;
        diddy::host_request_t request{};
        REQUIRE(diddy::wire::decode(bytes.data(), bytes.size(), request));
        CHECK(request.verb == "list");
        const Bytes command_bytes = extreme_values<diddy::command_t>(random).bytes;
        diddy::command_t command{};
        REQUIRE(diddy::wire::decode(command_bytes.data(), command_bytes.size(), command));
        non_finite += !std::isfinite(command.x);
    }
    CHECK(non_finite > 0);
}

TEST_CASE("bus-fuzzer: bad names change no component that could be real", "[wire][bus-fuzzer]") {
    Random random(42);
    const auto& names = hostile_component_names();
    const auto paths = hostile_install_paths(settings);
    for (int i = 0; i < packets_per_kind; ++i) {
        const Bytes bytes = bad_names(random, settings).bytes;
        diddy::host_request_t request{};
        REQUIRE(diddy::wire::decode(bytes.data(), bytes.size(), request));
        CHECK(request.verb != "list");
        if (request.verb == "install") {
            CHECK(std::find(paths.begin(), paths.end(), request.path) != paths.end());
        } else {
            CHECK(std::find(names.begin(), names.end(), request.component) != names.end());
        }
        CHECK(harmless(bytes, settings));
    }
}

TEST_CASE("bus-fuzzer: the guard stops a request that could change a real component", "[wire][bus-fuzzer]") {
    diddy::host_request_t request{};
    request.verb = "stop";
    request.component = "pathfinder";
    Bytes bytes = test::wire::encoded(request);
    CHECK_FALSE(harmless(bytes, settings));
    bytes.push_back(0xab);  // LCM's own decode ignores what trails, so a host might too
    CHECK_FALSE(harmless(bytes, settings));
    request.component = "..";
    CHECK(harmless(test::wire::encoded(request), settings));
    request.verb = "install";
    request.path = "/usr/lib/diddy/pathfinder.so";
    CHECK_FALSE(harmless(test::wire::encoded(request), settings));
    request.verb = "list";
    CHECK(harmless(test::wire::encoded(request), settings));
}

TEST_CASE("bus-fuzzer: impossible gotos are outside any arena or not numbers", "[wire][bus-fuzzer]") {
    Random random(42);
    for (int i = 0; i < packets_per_kind; ++i) {
        const Bytes bytes = impossible_gotos(random).bytes;
        diddy::command_t command{};
        REQUIRE(diddy::wire::decode(bytes.data(), bytes.size(), command));
        CHECK((command.action == diddy::command_t::GOTO || command.action == diddy::command_t::APPEND));
        // Both far out, or NaN (which compares false).
        CHECK_FALSE(std::fabs(command.x) < 1e8);
        CHECK_FALSE(std::fabs(command.y) < 1e8);
    }
}

TEST_CASE("bus-fuzzer: the same seed makes the same packets", "[wire][bus-fuzzer]") {
    for (const auto& [kind, name] : kind_names()) {
        for (const ChannelContract& channel : bus_contract()) {
            Random first(7);
            Random second(7);
            INFO(name << " on " << channel.channel);
            CHECK(channel.make(kind, first, settings).bytes == channel.make(kind, second, settings).bytes);
        }
    }
}
