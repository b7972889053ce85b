// Array counts that lie: LCM's decode resizes the vector to the count before it reads an
// element, so -1 throws and 2^31-1 or 10^6 allocate far more than the packet could hold.
#include "wire_samples.hpp"

#include "diddy/wire_check.hpp"

#include <catch2/catch.hpp>

#include <climits>
#include <stdexcept>

using namespace test::wire;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

namespace {

// Puts `lie` in the count of every variable array of every type's sample, one at a time, and
// checks the refusal names the array, the count and (for a positive one) the bytes it needs:
// the count times LCM's own size of an empty element.
std::size_t check_every_count(std::int64_t lie) {
    std::size_t checked = 0;
    for_each_type([&](auto none) {
        using T = decltype(none);
        const Sample<T> made = sample<T>();
        for (const ArrayField& array : made.arrays) {
            Bytes bytes = made.bytes;
            REQUIRE(bytes.size() < 4096);  // a small packet
            write_big_endian(bytes, count_offset<T>(array), array.count_bytes, lie);
            std::string why;
            T decoded{};
            INFO(array.path << " with count " << lie);
            CHECK_FALSE(diddy::wire::decode(bytes.data(), bytes.size(), decoded, &why));
            CHECK_THAT(why, StartsWith(array.path + ": count " + std::to_string(lie) + " "));
            if (lie < 0) {
                CHECK_THAT(why, Contains("is negative"));
            } else {
                const std::uint64_t needed = static_cast<std::uint64_t>(lie) * array.smallest_element;
                CHECK_THAT(why, Contains("needs at least " + std::to_string(needed) + " bytes, "));
            }
            ++checked;
        }
    });
    return checked;
}

}  // namespace

TEST_CASE("an array count of -1 is refused, naming the array", "[wire]") {
    CHECK(check_every_count(-1) >= 7);  // the arrays of today's samples
}

TEST_CASE("an array count of 2^31-1 is refused with the bytes it needs", "[wire]") {
    CHECK(check_every_count(INT32_MAX) >= 7);  // the arrays of today's samples
}

TEST_CASE("an array count of 10^6 in a small packet is refused with the bytes it needs", "[wire]") {
    CHECK(check_every_count(1000000) >= 7);  // the arrays of today's samples
}

TEST_CASE("the count is read where the sample's array count is", "[wire]") {
    // count_offset() finds counts by difference; here it is checked against a layout worked
    // out by hand: fingerprint 8, utime 8, sensor (length 4, 21 characters, NUL), seq 8, then n_loads.
    const ArrayField loads = sample<diddy::measurement_t>().arrays.at(0);
    REQUIRE(loads.path == "measurement_t.loads");
    CHECK(count_offset<diddy::measurement_t>(loads) == 8 + 8 + 4 + sizeof("measurement_t.sensor") + 8);
    CHECK(loads.smallest_element == 4 + 1 + 8);  // an empty description and a double
}

TEST_CASE("without the check, LCM's own decode throws on an array count of -1", "[wire]") {
    const Sample<diddy::measurement_t> made = sample<diddy::measurement_t>();
    Bytes bytes = made.bytes;
    write_big_endian(bytes, count_offset<diddy::measurement_t>(made.arrays.at(0)), 4, -1);
    diddy::measurement_t decoded{};
    CHECK_THROWS_AS(decoded.decode(bytes.data(), 0, static_cast<int>(bytes.size())), std::length_error);
}
