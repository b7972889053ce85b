// String length prefixes that lie: LCM's decode assigns length - 1 characters, so a length of
// 0 or less throws std::length_error out of it; a length past the end it refuses by itself.
#include "wire_samples.hpp"

#include "diddy/wire_check.hpp"

#include <catch2/catch.hpp>

#include <climits>
#include <stdexcept>

using namespace test::wire;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

namespace {

constexpr std::int64_t one_past_the_end = 1LL << 40;  // stands for "the bytes left + 1"

// Puts `lie` in the length prefix of every string of every type's sample, one at a time, and
// checks that each is refused with a why naming that string. Returns how many were checked.
std::size_t check_every_string(std::int64_t lie) {
    std::size_t checked = 0;
    for_each_type([&](auto none) {
        using T = decltype(none);
        const Sample<T> made = sample<T>();
        for (const std::string& content : made.strings) {
            const Occurrences found = find_all(made.bytes, string_encoding(content));
            REQUIRE(found.count == 1);
            const std::size_t prefix = found.first;
            const std::int64_t length = lie == one_past_the_end
                                            ? static_cast<std::int64_t>(made.bytes.size() - prefix - 4) + 1
                                            : lie;
            Bytes bytes = made.bytes;
            write_big_endian(bytes, prefix, 4, length);
            std::string why;
            T decoded{};
            INFO(content << " with length " << length);
            CHECK_FALSE(diddy::wire::decode(bytes.data(), bytes.size(), decoded, &why));
            // The content is the string's own path.
            CHECK_THAT(why, StartsWith(content + ": string length " + std::to_string(length) + " ") &&
                                Contains("(byte " + std::to_string(prefix) + ")"));
            ++checked;
        }
    });
    return checked;
}

}  // namespace

TEST_CASE("a string length of 0 is refused, naming the string", "[wire]") {
    CHECK(check_every_string(0) >= 60);  // the strings of today's samples
}

TEST_CASE("a string length of -1 is refused, naming the string", "[wire]") {
    CHECK(check_every_string(-1) >= 60);  // the strings of today's samples
}

TEST_CASE("a string length of INT32_MIN is refused, naming the string", "[wire]") {
    CHECK(check_every_string(INT32_MIN) >= 60);  // the strings of today's samples
}

TEST_CASE("a string length one past the bytes left is refused, naming the string", "[wire]") {
    CHECK(check_every_string(one_past_the_end) >= 60);  // the strings of today's samples
}

TEST_CASE("without the check, LCM's own decode throws on a string length of 0", "[wire]") {
    // Why the check exists: this exception would escape any handler that trusts decode's
    // return value, and end the process.
    const Sample<diddy::host_request_t> made = sample<diddy::host_request_t>();
    Bytes bytes = made.bytes;
    write_big_endian(bytes, find_all(bytes, string_encoding("host_request_t.host")).first, 4, 0);
    diddy::host_request_t decoded{};
    CHECK_THROWS_AS(decoded.decode(bytes.data(), 0, static_cast<int>(bytes.size())), std::length_error);
}
