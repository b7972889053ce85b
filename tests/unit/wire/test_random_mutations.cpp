// A seeded campaign of broken messages of every type: the check never throws, and whatever it
// lets through, LCM's own decode reads to the last byte without throwing or allocating more
// than a small multiple of the packet.
#include "allocation_counter.hpp"
#include "wire_samples.hpp"

#include "diddy/wire_check.hpp"

#include <catch2/catch.hpp>

#include <climits>
#include <random>

using namespace test::wire;

namespace {

constexpr int mutations = 200000;
constexpr std::uint32_t seed = 0x5eed;
// Decode's allocations per byte of packet, at most. The worst legitimate case is an array of
// empty component_status_t: 43 bytes on the wire each, one C++ object of about 280 bytes.
constexpr std::size_t allocation_per_byte = 16;

// What happened to one broken message.
struct Verdict {
    bool well_formed = false;
    bool refused_without_why = false;
    bool decode_failed = false;  // LCM's decode threw or did not read exactly the message
    std::size_t allocated = 0;
};

template <class T>
Verdict judge(const Bytes& bytes) {
    Verdict verdict;
    std::string why;
    verdict.well_formed = diddy::wire::well_formed<T>(bytes.data(), bytes.size(), &why);
    if (!verdict.well_formed) {
        verdict.refused_without_why = why.empty();
        return verdict;
    }
    T decoded{};
    const Allocations before = allocations_so_far();
    try {
        verdict.decode_failed = decoded.decode(bytes.data(), 0, static_cast<int>(bytes.size())) != static_cast<int>(bytes.size());
    } catch (...) {
        verdict.decode_failed = true;
    }
    verdict.allocated = allocations_so_far().bytes - before.bytes;
    return verdict;
}

// A valid message to break, and where its strings' lengths and arrays' counts are.
struct Target {
    std::string name;
    Bytes bytes;
    std::vector<std::size_t> field_offsets;
    Verdict (*judge)(const Bytes&);
};

template <class T>
void add_targets(std::vector<Target>& targets) {
    for (int elements = 0; elements <= 2; ++elements) {
        const Sample<T> made = sample<T>(elements);
        Target target{T::getTypeName() + std::string(" with ") + std::to_string(elements), made.bytes, {}, &judge<T>};
        for (const std::string& content : made.strings) {
            target.field_offsets.push_back(find_all(made.bytes, string_encoding(content)).first);
        }
        if (elements == 2) {
            for (const ArrayField& array : made.arrays) {
                target.field_offsets.push_back(count_offset<T>(array) + static_cast<std::size_t>(array.count_bytes) - 4);
            }
        }
        targets.push_back(std::move(target));
    }
}

// Bit flips, byte replacements, int32 overwrites with nasty values (anywhere, or on a length
// or count), truncations and appended bytes, one to three of them per message.
class Mutator {
public:
    explicit Mutator(std::uint32_t seed) : random_(seed) {}

    Bytes mutate(const Target& target) {
        Bytes bytes = target.bytes;
        const int times = pick(1, 3);
        for (int i = 0; i < times; ++i) {
            mutate_once(bytes, target);
        }
        return bytes;
    }

private:
    int pick(int low, int high) { return std::uniform_int_distribution<int>(low, high)(random_); }
    std::size_t anywhere(const Bytes& bytes) { return static_cast<std::size_t>(pick(0, static_cast<int>(bytes.size()) - 1)); }

    std::int32_t nasty(const Bytes& bytes) {
        const std::int32_t values[] = {0, -1, 1, 2, 5, INT32_MIN, INT32_MAX, 1000000, 0x7fff, 0xffff, 255, 256,
                                       static_cast<std::int32_t>(bytes.size()), static_cast<std::int32_t>(bytes.size()) + 1,
                                       -static_cast<std::int32_t>(bytes.size())};
        return values[pick(0, static_cast<int>(std::size(values)) - 1)];
    }

    void mutate_once(Bytes& bytes, const Target& target) {
        if (bytes.empty()) {
            bytes.push_back(static_cast<std::uint8_t>(pick(0, 255)));
            return;
        }
        switch (pick(0, 5)) {
        case 0:
            bytes[anywhere(bytes)] ^= static_cast<std::uint8_t>(1u << pick(0, 7));
            break;
        case 1:
            bytes[anywhere(bytes)] = static_cast<std::uint8_t>(pick(0, 255));
            break;
        case 2:
            if (bytes.size() >= 4) {
                write_big_endian(bytes, static_cast<std::size_t>(pick(0, static_cast<int>(bytes.size()) - 4)), 4, nasty(bytes));
            }
            break;
        case 3:
            if (!target.field_offsets.empty()) {
                const std::size_t at = target.field_offsets[static_cast<std::size_t>(pick(0, static_cast<int>(target.field_offsets.size()) - 1))];
                if (at + 4 <= bytes.size()) {
                    write_big_endian(bytes, at, 4, nasty(bytes));
                }
            }
            break;
        case 4:
            bytes.resize(anywhere(bytes));
            break;
        default:
            for (int extra = pick(1, 8); extra > 0; --extra) {
                bytes.push_back(static_cast<std::uint8_t>(pick(0, 255)));
            }
        }
    }

    std::mt19937 random_;
};

}  // namespace

TEST_CASE("a seeded campaign of broken messages never throws, and what passes decodes", "[wire]") {
    std::vector<Target> targets;
    for_each_type([&](auto none) { add_targets<decltype(none)>(targets); });

    Mutator mutator(seed);
    std::size_t passed = 0;
    std::size_t worst_allocation = 0;
    std::vector<std::string> failures;
    for (int i = 0; i < mutations; ++i) {
        const Target& target = targets[static_cast<std::size_t>(i) % targets.size()];
        const Bytes bytes = mutator.mutate(target);
        const Verdict verdict = target.judge(bytes);
        passed += verdict.well_formed ? 1 : 0;
        worst_allocation = std::max(worst_allocation, verdict.allocated);
        const bool too_much = verdict.allocated > allocation_per_byte * bytes.size();
        if ((verdict.decode_failed || verdict.refused_without_why || too_much) && failures.size() < 10) {
            failures.push_back("mutation " + std::to_string(i) + " of " + target.name + ": " +
                               (verdict.decode_failed ? "LCM's decode failed on a well-formed message"
                                : too_much ? "decode allocated " + std::to_string(verdict.allocated) + " bytes for " +
                                                 std::to_string(bytes.size())
                                           : "refused without a why"));
        }
    }
    INFO("well-formed after mutation: " << passed << " of " << mutations << "; most decode allocated: " << worst_allocation);
    for (const std::string& failure : failures) {
        FAIL_CHECK(failure);
    }
    CHECK(failures.empty());
    // Both sides of the check are exercised: enough passes to test decode, enough refusals.
    CHECK(passed > mutations / 20);
    CHECK(passed < mutations / 2);
}
