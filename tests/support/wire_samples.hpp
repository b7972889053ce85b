#pragma once
// Valid messages of every diddy type with recognisable contents, and where their strings and
// array counts sit in the encoding: for the tests and tools that then break them on purpose.

#include "message_fields.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace test::wire {

using Bytes = std::vector<std::uint8_t>;

// A variable array of a sample, e.g. "host_status_t.components[0].refused".
struct ArrayField {
    std::string path;
    int count_bytes;                 // how wide the member that counts it is
    std::uint64_t smallest_element;  // LCM's own encoded size of an empty element
};

// Fills a message with values that all differ, and every string with its own path
// ("host_status_t.components[1].name"): a test can find each string in the encoding and
// knows what a why about it must name. Every variable array gets `elements` elements, but
// the one at `shorter_array` gets one fewer (see count_offset).
class SampleFiller {
public:
    SampleFiller(std::string root, int elements, std::string shorter_array)
        : path_(std::move(root)), elements_(elements), shorter_array_(std::move(shorter_array)) {}

    template <class Int>
    void integer(const char*, Int& value) { value = static_cast<Int>(++counter_); }
    void flag(const char*, std::int8_t& value) { value = 1; }
    void real(const char*, double& value) { value = 0.5 * ++counter_; }
    template <std::size_t N>
    void reals(const char* name, double (&values)[N]) {
        for (double& value : values) {
            real(name, value);
        }
    }
    void text(const char* name, std::string& value) {
        value = path_ + "." + name;
        strings.push_back(value);
    }
    template <class Count, class Element>
    void array(const char* name, Count& count, std::vector<Element>& elements) {
        const std::string array_path = path_ + "." + name;
        const int size = array_path == shorter_array_ ? elements_ - 1 : elements_;
        arrays.push_back({array_path, static_cast<int>(sizeof(Count)),
                          static_cast<std::uint64_t>(Element{}._getEncodedSizeNoHash())});
        count = static_cast<Count>(size);
        elements.assign(static_cast<std::size_t>(size), Element{});
        const std::string outer = path_;
        for (int i = 0; i < size; ++i) {
            path_ = array_path + "[" + std::to_string(i) + "]";
            visit_fields(elements[static_cast<std::size_t>(i)], *this);
        }
        path_ = outer;
    }

    std::vector<std::string> strings;  // every string's content, which is its path
    std::vector<ArrayField> arrays;

private:
    std::string path_;
    int elements_;
    std::string shorter_array_;
    int counter_ = 0;
};

// What LCM's encode writes. It writes strlen() characters of a string but counts size():
// for a string with a NUL inside the two differ, and what was written is what counts.
template <class T>
Bytes encoded(const T& message) {
    Bytes bytes(static_cast<std::size_t>(message.getEncodedSize()));
    const int used = message.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
    bytes.resize(used < 0 ? 0 : static_cast<std::size_t>(used));
    return bytes;
}

template <class T>
struct Sample {
    T message;
    Bytes bytes;
    std::vector<std::string> strings;
    std::vector<ArrayField> arrays;
};

template <class T>
Sample<T> sample(int elements = 2, const std::string& shorter_array = "") {
    Sample<T> made{};  // value-initialised: every member of the LCM class starts at zero
    SampleFiller filler(T::getTypeName(), elements, shorter_array);
    visit_fields(made.message, filler);
    made.bytes = test::wire::encoded(made.message);  // qualified: diddy::encoded is found by ADL too
    made.strings = std::move(filler.strings);
    made.arrays = std::move(filler.arrays);
    return made;
}

inline void write_big_endian(Bytes& bytes, std::size_t at, int width, std::int64_t value) {
    for (int i = 0; i < width; ++i) {
        const int shift = 8 * (width - 1 - i);
        bytes.at(at + static_cast<std::size_t>(i)) = static_cast<std::uint8_t>(static_cast<std::uint64_t>(value) >> shift);
    }
}

inline Bytes big_endian(int width, std::int64_t value) {
    Bytes bytes(static_cast<std::size_t>(width));
    write_big_endian(bytes, 0, width, value);
    return bytes;
}

// How often `needle` occurs in `bytes`, and where the first one starts (npos when none).
struct Occurrences {
    std::size_t count = 0;
    std::size_t first = std::string::npos;
};

inline Occurrences find_all(const Bytes& bytes, const Bytes& needle) {
    Occurrences found;
    for (auto at = bytes.begin(); (at = std::search(at, bytes.end(), needle.begin(), needle.end())) != bytes.end(); ++at) {
        if (found.count++ == 0) {
            found.first = static_cast<std::size_t>(at - bytes.begin());
        }
    }
    return found;
}

// The int32 length prefix, characters and NUL of the string holding `content`, as LCM writes them.
inline Bytes string_encoding(const std::string& content) {
    Bytes bytes = big_endian(4, static_cast<std::int64_t>(content.size()) + 1);
    bytes.insert(bytes.end(), content.begin(), content.end());
    bytes.push_back(0);
    return bytes;
}

// Where the count of `array` starts in sample<T>(elements).bytes. The encodings with that many
// elements and with one fewer first differ in the count's last byte: everything before is the same.
template <class T>
std::size_t count_offset(const ArrayField& array, int elements = 2) {
    const Bytes full = sample<T>(elements).bytes;
    const Bytes shorter = sample<T>(elements, array.path).bytes;
    const auto first_difference = std::mismatch(full.begin(), full.end(), shorter.begin(), shorter.end()).first;
    return static_cast<std::size_t>(first_difference - full.begin()) - static_cast<std::size_t>(array.count_bytes - 1);
}

}  // namespace test::wire
