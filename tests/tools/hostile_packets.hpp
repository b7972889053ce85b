#pragma once
// Every kind of hostile packet bus-fuzzer sends, made for any type of the bus contract.

#include "extreme_values.hpp"
#include "host_and_command_packets.hpp"
#include "long_strings.hpp"
#include "packet_basics.hpp"

#include <climits>
#include <optional>
#include <type_traits>

namespace bus_fuzzer {

enum class Kind { random, fingerprint_tail, lying_counts, lying_strings, extreme_values, long_strings, bad_names, impossible_gotos };

inline const std::vector<std::pair<Kind, std::string>>& kind_names() {
    static const std::vector<std::pair<Kind, std::string>> names = {
        {Kind::random, "random"},
        {Kind::fingerprint_tail, "fingerprint-tail"},
        {Kind::lying_counts, "lying-counts"},
        {Kind::lying_strings, "lying-strings"},
        {Kind::extreme_values, "extreme-values"},
        {Kind::long_strings, "long-strings"},
        {Kind::bad_names, "bad-names"},
        {Kind::impossible_gotos, "impossible-gotos"},
    };
    return names;
}

// The type's fingerprint and random bytes, 9 to 80 in all.
template <class T>
Made fingerprint_tail(Random& random) {
    Bytes bytes = test::wire::big_endian(8, T::getHash());
    const Bytes tail = random_bytes(random, between(random, 1, 72));
    bytes.insert(bytes.end(), tail.begin(), tail.end());
    return Made::packet(std::move(bytes));
}

// A valid small message whose count of one variable array is -1, 2^31-1 or 10^6.
template <class T>
Made lying_counts(Random& random) {
    const test::wire::Sample<T> made = test::wire::sample<T>(1);
    if (made.arrays.empty()) {
        return Made::none("no variable arrays");
    }
    const test::wire::ArrayField& array = one_of(random, made.arrays);
    Bytes bytes = made.bytes;
    test::wire::write_big_endian(bytes, test::wire::count_offset<T>(array, 1), array.count_bytes,
                                 one_of<std::int64_t>(random, {-1, INT32_MAX, 1000000}));
    return Made::packet(std::move(bytes));
}

// A valid small message whose length prefix of one string is 0, -1, or far past the end.
template <class T>
Made lying_strings(Random& random) {
    const test::wire::Sample<T> made = test::wire::sample<T>(1);
    if (made.strings.empty()) {
        return Made::none("no strings");
    }
    Bytes bytes = made.bytes;
    const std::size_t at = test::wire::find_all(bytes, test::wire::string_encoding(one_of(random, made.strings))).first;
    test::wire::write_big_endian(bytes, at, 4, one_of<std::int64_t>(random, {0, -1, INT32_MIN, INT32_MAX, 1000000000}));
    return Made::packet(std::move(bytes));
}

template <class T>
Made extreme_values(Random& random) {
    T message = test::wire::sample<T>(1).message;
    ExtremeValues extremes(random);
    test::wire::visit_fields(message, extremes);
    if constexpr (std::is_same_v<T, diddy::host_request_t>) {
        // Every host answers "list" and changes nothing: the numbers are what is tested.
        message.host = "";
        message.verb = "list";
    }
    return Made::packet(test::wire::encoded(message));
}

template <class T>
Made make_packet(Kind kind, Random& random, const Settings& settings) {
    switch (kind) {
    case Kind::random:
        return Made::packet(random_bytes(random, between(random, 0, 200)));
    case Kind::fingerprint_tail:
        return fingerprint_tail<T>(random);
    case Kind::lying_counts:
        return lying_counts<T>(random);
    case Kind::lying_strings:
        return lying_strings<T>(random);
    case Kind::extreme_values:
        return extreme_values<T>(random);
    case Kind::long_strings:
        return long_strings<T>(random);
    case Kind::bad_names:
        if constexpr (std::is_same_v<T, diddy::host_request_t>) {
            return bad_names(random, settings);
        }
        return Made::none("only for host_request_t");
    case Kind::impossible_gotos:
        if constexpr (std::is_same_v<T, diddy::command_t>) {
            return impossible_gotos(random);
        }
        return Made::none("only for command_t");
    }
    return Made::none("unknown kind");
}

}  // namespace bus_fuzzer
