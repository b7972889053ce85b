#pragma once
// long-strings: valid encodings with one string of 100 kB, plain, with NULs inside, with
// invalid UTF-8, or both. LCM's encode writes strlen() characters, so the NULs and odd bytes
// are written into the encoding afterwards, inside the string's own length.

#include "packet_basics.hpp"

namespace bus_fuzzer {

inline constexpr std::size_t long_string_size = 100 * 1000;

// Replaces the string that holds `target` (a sample's strings hold their own paths).
class ReplaceString : public test::wire::FieldVisitor<ReplaceString> {
public:
    ReplaceString(std::string target, std::string replacement)
        : target_(std::move(target)), replacement_(std::move(replacement)) {}

    void text(const char*, std::string& value) {
        if (value == target_) {
            value = replacement_;
        }
    }

private:
    std::string target_;
    std::string replacement_;
};

// Writes NULs and/or invalid UTF-8 (a lone continuation byte, 0xff, an overlong '/', a UTF-16
// surrogate, a sequence cut short) over the characters of a string encoded at `at`.
inline void spoil_characters(Bytes& bytes, std::size_t at, std::size_t characters, bool nuls, bool bad_utf8) {
    static const std::vector<Bytes> invalid = {{0x80}, {0xff}, {0xc0, 0xaf}, {0xed, 0xa0, 0x80}, {0xe2, 0x82}};
    const std::size_t first = at + 4;
    for (std::size_t offset = 17; offset + 3 < characters; offset += 997) {
        if (nuls) {
            bytes[first + offset] = 0;
        }
        if (bad_utf8) {
            const Bytes& sequence = invalid[(offset / 997) % invalid.size()];
            std::copy(sequence.begin(), sequence.end(), bytes.begin() + static_cast<std::ptrdiff_t>(first + offset + 1));
        }
    }
}

template <class T>
Made long_strings(Random& random) {
    test::wire::Sample<T> made = test::wire::sample<T>(1);
    if (made.strings.empty()) {
        return Made::none("no strings");
    }
    const std::string& target = one_of(random, made.strings);
    std::string replacement = target + ":";
    replacement.resize(long_string_size, 'A');
    ReplaceString replace(target, replacement);
    test::wire::visit_fields(made.message, replace);
    Bytes bytes = test::wire::encoded(made.message);
    const std::size_t at = test::wire::find_all(bytes, test::wire::string_encoding(replacement)).first;
    const std::size_t style = between(random, 0, 3);  // plain, NULs, invalid UTF-8, both
    spoil_characters(bytes, at, replacement.size(), style & 1, style & 2);
    return Made::packet(std::move(bytes));
}

}  // namespace bus_fuzzer
