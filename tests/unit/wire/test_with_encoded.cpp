// with_encoded() (diddy/encoded.hpp), the encoding Context::publish and Bus::publish use: the
// very bytes encoded() gives, from the stack without an allocation when they are few.
#include "allocation_counter.hpp"
#include "wire_samples.hpp"

#include <diddy/encoded.hpp>
#include <diddy/measurement_t.hpp>

#include <catch2/catch.hpp>

#include <string>

using namespace test::wire;

namespace {

// The bytes with_encoded() handed over, and how many allocations it made meanwhile.
template <class Message>
std::optional<std::string> through_with_encoded(const Message& message, std::size_t& allocations) {
    std::optional<std::string> bytes;
    const Allocations before = allocations_so_far();
    const bool ok = diddy::with_encoded(message, [&](const void* data, std::size_t size) {
        allocations = allocations_so_far().calls - before.calls;  // before the copy below
        bytes.emplace(static_cast<const char*>(data), size);
    });
    REQUIRE(ok == bytes.has_value());
    return bytes;
}

diddy::measurement_t measurement(const std::string& sensor) {
    diddy::measurement_t message{};
    message.utime = 1'000'000;
    message.sensor = sensor;
    message.n_loads = 1;
    message.loads.resize(1);
    message.loads[0].description = "bearing";
    message.loads[0].value = 90.0;
    return message;
}

}  // namespace

TEMPLATE_TEST_CASE("with_encoded hands over the bytes encoded() gives, allocating nothing when they fit its buffer",
                   "[wire]", DIDDY_LCM_TYPES) {
    const Sample<TestType> made = sample<TestType>();
    std::size_t allocations = 0;
    const auto bytes = through_with_encoded(made.message, allocations);
    REQUIRE(bytes);
    CHECK(*bytes == diddy::encoded(made.message).value());
    // Every type a step publishes fits (the statuses' samples do not: they take encoded()'s path).
    if (made.bytes.size() <= diddy::kEncodedOnStack) CHECK(allocations == 0);
}

TEST_CASE("with_encoded encodes a message larger than its stack buffer as encoded() does", "[wire]") {
    const diddy::measurement_t large = measurement(std::string(2 * diddy::kEncodedOnStack, 's'));
    std::size_t allocations = 0;
    const auto bytes = through_with_encoded(large, allocations);
    REQUIRE(bytes);
    CHECK(bytes->size() > diddy::kEncodedOnStack);
    CHECK(*bytes == diddy::encoded(large).value());
    CHECK(allocations >= 1);  // encoded()'s string: the count sees what the small ones do not make
}

TEST_CASE("with_encoded hands over only the bytes LCM wrote, for a string with a NUL in it too", "[wire]") {
    // LCM writes such a string up to its NUL, fewer bytes than getEncodedSize() counts.
    const diddy::measurement_t with_nul = measurement(std::string("mag\0netometer", 13));
    std::size_t allocations = 0;
    const auto bytes = through_with_encoded(with_nul, allocations);
    REQUIRE(bytes);
    CHECK(bytes->size() < static_cast<std::size_t>(with_nul.getEncodedSize()));
    CHECK(*bytes == diddy::encoded(with_nul).value());
}
