// What a valid message must get through: every type's sample is well-formed, allocates nothing
// to check, and decodes to the very message that was encoded.
#include "allocation_counter.hpp"
#include "wire_samples.hpp"

#include "diddy/wire_check.hpp"

#include <catch2/catch.hpp>

#include <bit>
#include <filesystem>
#include <set>

using namespace test::wire;

namespace {

// Every field of a message as "path=value" lines, doubles bit for bit: two messages are
// equal exactly when these are.
class FieldListing {
public:
    explicit FieldListing(std::string root) : path_(std::move(root)) {}

    template <class Int>
    void integer(const char* name, Int& value) { add(name, std::to_string(value)); }
    void flag(const char* name, std::int8_t& value) { add(name, std::to_string(value)); }
    void real(const char* name, double& value) { add(name, std::to_string(std::bit_cast<std::uint64_t>(value))); }
    template <std::size_t N>
    void reals(const char* name, double (&values)[N]) {
        for (double& value : values) {
            real(name, value);
        }
    }
    void text(const char* name, std::string& value) { add(name, '"' + value + '"'); }
    template <class Count, class Element>
    void array(const char* name, Count& count, std::vector<Element>& elements) {
        add(name, "count " + std::to_string(count) + ", size " + std::to_string(elements.size()));
        const std::string outer = path_;
        for (std::size_t i = 0; i < elements.size(); ++i) {
            path_ = outer + "." + name + "[" + std::to_string(i) + "]";
            visit_fields(elements[i], *this);
        }
        path_ = outer;
    }

    std::vector<std::string> lines;

private:
    void add(const char* name, const std::string& value) { lines.push_back(path_ + "." + name + "=" + value); }
    std::string path_;
};

// Every variable array of the message gets `elements` empty elements: the most C++ objects
// decode can be made to build per byte of a well-formed message.
class DenseArrays : public FieldVisitor<DenseArrays> {
public:
    explicit DenseArrays(int elements) : elements_(elements) {}
    template <class Count, class Element>
    void array(const char*, Count& count, std::vector<Element>& elements) {
        count = static_cast<Count>(elements_);
        elements.assign(static_cast<std::size_t>(elements_), Element{});
    }

private:
    int elements_;
};

template <class T>
std::vector<std::string> fields_of(T message) {
    FieldListing listing(T::getTypeName());
    visit_fields(message, listing);
    return listing.lines;
}

}  // namespace

TEMPLATE_TEST_CASE("a valid message is well-formed and decodes to the same fields", "[wire]", DIDDY_LCM_TYPES) {
    const Sample<TestType> made = sample<TestType>();
    std::string why;
    REQUIRE(diddy::wire::well_formed<TestType>(made.bytes.data(), made.bytes.size(), &why));
    CHECK(why.empty());

    TestType decoded{};
    REQUIRE(diddy::wire::decode(made.bytes.data(), made.bytes.size(), decoded, &why));
    CHECK(fields_of(decoded) == fields_of(made.message));
    CHECK(encoded(decoded) == made.bytes);
}

TEMPLATE_TEST_CASE("checking a valid message allocates nothing", "[wire]", DIDDY_LCM_TYPES) {
    const Sample<TestType> made = sample<TestType>();
    std::string why;
    const Allocations before = allocations_so_far();
    const bool ok = diddy::wire::well_formed<TestType>(made.bytes.data(), made.bytes.size(), &why);
    const Allocations after = allocations_so_far();
    REQUIRE(ok);
    CHECK(after.calls == before.calls);
}

TEMPLATE_TEST_CASE("decoding the densest arrays allocates a small multiple of the message", "[wire]",
                   DIDDY_LCM_TYPES) {
    TestType dense{};
    DenseArrays filler(1000);
    visit_fields(dense, filler);
    const Bytes bytes = encoded(dense);
    REQUIRE(diddy::wire::well_formed<TestType>(bytes.data(), bytes.size()));
    TestType decoded{};
    const Allocations before = allocations_so_far();
    const int used = decoded.decode(bytes.data(), 0, static_cast<int>(bytes.size()));
    const std::size_t allocated = allocations_so_far().bytes - before.bytes;
    REQUIRE(used == static_cast<int>(bytes.size()));
    INFO(bytes.size() << " bytes, decode allocated " << allocated);
    CHECK(allocated <= 16 * bytes.size());
}

TEMPLATE_TEST_CASE("the smallest encoding is LCM's encoding of an empty message", "[wire]", DIDDY_LCM_TYPES) {
    // Value-initialised: strings empty, counts 0, arrays empty. The generator computes its
    // smallest size from the .lcm file; LCM computes this from the class it generated.
    const TestType empty{};
    CHECK(diddy::wire::detail::Checker<TestType>::smallest == static_cast<std::uint64_t>(empty._getEncodedSizeNoHash()));
    const Bytes bytes = encoded(empty);
    CHECK(diddy::wire::well_formed<TestType>(bytes.data(), bytes.size()));
}

TEST_CASE("the tests cover every type in lcmtypes/", "[wire]") {
    std::set<std::string> files;
    for (const auto& entry : std::filesystem::directory_iterator(LCMTYPES_DIR)) {
        if (entry.path().extension() == ".lcm") {
            files.insert(entry.path().stem().string());
        }
    }
    std::set<std::string> tested;
    for_each_type([&](auto none) { tested.insert(decltype(none)::getTypeName()); });
    CHECK(tested == files);
}
