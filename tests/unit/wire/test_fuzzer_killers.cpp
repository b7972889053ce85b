// The two packets the bus fuzzer first killed diddy processes with, and their random kin.
#include "wire_samples.hpp"

#include "diddy/wire_check.hpp"

#include <catch2/catch.hpp>

#include <random>
#include <stdexcept>

using namespace test::wire;
using Catch::Matchers::StartsWith;

namespace {

// The type's fingerprint, then `tail` bytes: from `fixed` where given, else random.
template <class T>
Bytes fingerprint_then(std::size_t tail, std::mt19937& random, const Bytes& fixed = {}) {
    Bytes bytes = big_endian(8, T::getHash());
    std::uniform_int_distribution<int> byte(0, 255);
    for (std::size_t i = 0; i < tail; ++i) {
        bytes.push_back(i < fixed.size() ? fixed[i] : static_cast<std::uint8_t>(byte(random)));
    }
    return bytes;
}

template <class T>
void check_random_tails_refused(std::size_t tail, const char* first_string) {
    std::mt19937 random(20240611);
    std::size_t refused = 0;
    const int packets = 20000;
    for (int i = 0; i < packets; ++i) {
        const Bytes bytes = fingerprint_then<T>(tail, random);
        T decoded{};
        std::string why;
        if (!diddy::wire::decode(bytes.data(), bytes.size(), decoded, &why)) {
            ++refused;
        }
    }
    CHECK(refused == static_cast<std::size_t>(packets));

    // The one that killed: a first string whose length is not positive.
    Bytes killer = fingerprint_then<T>(tail, random);
    const std::size_t length_at = find_all(sample<T>().bytes, string_encoding(first_string)).first;
    write_big_endian(killer, length_at, 4, -1);
    T decoded{};
    CHECK_THROWS_AS(decoded.decode(killer.data(), 0, static_cast<int>(killer.size())), std::length_error);
    std::string why;
    CHECK_FALSE(diddy::wire::decode(killer.data(), killer.size(), decoded, &why));
    CHECK_THAT(why, StartsWith(std::string(first_string) + ": string length -1 is less than 1"));
}

}  // namespace

TEST_CASE("a host_status_t fingerprint and 25 random bytes are refused", "[wire]") {
    std::mt19937 random;
    REQUIRE(fingerprint_then<diddy::host_status_t>(25, random).size() == 33);
    check_random_tails_refused<diddy::host_status_t>(25, "host_status_t.host");
}

TEST_CASE("a 28-byte host_request_t is refused", "[wire]") {
    // Fingerprint, utime, request_id and the host's length prefix: no bytes for anything else.
    check_random_tails_refused<diddy::host_request_t>(20, "host_request_t.host");
}
