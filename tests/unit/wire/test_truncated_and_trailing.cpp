// The frame of a message: not a byte missing, not a byte more, the type's own fingerprint.
#include "wire_samples.hpp"

#include "diddy/wire_check.hpp"

#include <catch2/catch.hpp>

#include <climits>

using namespace test::wire;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

TEMPLATE_TEST_CASE("a valid message cut at any length is refused", "[wire]", DIDDY_LCM_TYPES) {
    const Bytes bytes = sample<TestType>().bytes;
    std::size_t refused = 0;
    for (std::size_t size = 0; size < bytes.size(); ++size) {
        const Bytes cut(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(size));
        std::string why;
        TestType decoded{};
        // A throw would end the program: both are noexcept.
        const bool ok = diddy::wire::decode(cut.data(), cut.size(), decoded, &why);
        if (ok || why.find(" left (byte ") == std::string::npos) {
            FAIL_CHECK("cut at " << size << " of " << bytes.size() << ": ok " << ok << ", why \"" << why << "\"");
        } else {
            ++refused;
        }
    }
    CHECK(refused == bytes.size());
}

TEMPLATE_TEST_CASE("one byte after a valid message is refused", "[wire]", DIDDY_LCM_TYPES) {
    Bytes bytes = sample<TestType>().bytes;
    bytes.push_back(0);
    std::string why;
    CHECK_FALSE(diddy::wire::well_formed<TestType>(bytes.data(), bytes.size(), &why));
    CHECK(why == std::string(TestType::getTypeName()) + ": 1 byte trails the message (byte " +
                     std::to_string(bytes.size() - 1) + ")");
}

TEMPLATE_TEST_CASE("a wrong fingerprint is refused", "[wire]", DIDDY_LCM_TYPES) {
    const Bytes valid = sample<TestType>().bytes;
    for (int bit = 0; bit < 64; ++bit) {
        Bytes bytes = valid;
        bytes[static_cast<std::size_t>(bit / 8)] ^= static_cast<std::uint8_t>(1u << (bit % 8));
        std::string why;
        CHECK_FALSE(diddy::wire::well_formed<TestType>(bytes.data(), bytes.size(), &why));
        CHECK_THAT(why, StartsWith(std::string(TestType::getTypeName()) + ": fingerprint 0x") && Contains("(byte 0)"));
    }
}

TEST_CASE("a message of another type is refused by its fingerprint", "[wire]") {
    const Bytes request = sample<diddy::host_request_t>().bytes;
    std::string why;
    CHECK(diddy::wire::well_formed<diddy::host_request_t>(request.data(), request.size()));
    CHECK_FALSE(diddy::wire::well_formed<diddy::host_reply_t>(request.data(), request.size(), &why));
    CHECK_THAT(why, StartsWith("host_reply_t: fingerprint"));
}

TEST_CASE("sizes LCM's decode cannot take, and no bytes at all, are refused", "[wire]") {
    const Bytes bytes = sample<diddy::measurement_t>().bytes;
    std::string why;
    // Refused on the size alone: not one of those bytes past the buffer is read.
    CHECK_FALSE(diddy::wire::well_formed<diddy::measurement_t>(bytes.data(), std::size_t{INT_MAX} + 1, &why));
    CHECK_THAT(why, Contains("more than LCM's decode takes"));
    CHECK_FALSE(diddy::wire::well_formed<diddy::measurement_t>(nullptr, 0, &why));
    CHECK_THAT(why, StartsWith("measurement_t.fingerprint: needs 8 bytes, 0 left"));
    CHECK_FALSE(diddy::wire::well_formed<diddy::measurement_t>(nullptr, 40, &why));
    CHECK_THAT(why, Contains("null pointer"));
}
