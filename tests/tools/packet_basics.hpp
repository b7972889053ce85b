#pragma once
// What every kind of hostile packet is made with: the seeded random source, the settings
// from the command line, and the result of making one.

#include "wire_samples.hpp"

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace bus_fuzzer {

using test::wire::Bytes;
// The only source of randomness: seeded from --seed, so a run is repeatable.
using Random = std::mt19937_64;

struct Settings {
    std::string fifo_path;  // --fifo: an install path that blocks whoever opens it; "" = none
};

// One packet, or why this kind has none for this type.
struct Made {
    Bytes bytes;
    std::string not_applicable;  // empty when bytes is a packet to send

    static Made packet(Bytes bytes) { return {std::move(bytes), {}}; }
    static Made none(std::string why) { return {{}, std::move(why)}; }
};

inline std::size_t between(Random& random, std::size_t low, std::size_t high) {
    return std::uniform_int_distribution<std::size_t>(low, high)(random);
}

template <class T>
const T& one_of(Random& random, const std::vector<T>& choices) {
    return choices[between(random, 0, choices.size() - 1)];
}

inline Bytes random_bytes(Random& random, std::size_t size) {
    Bytes bytes(size);
    for (std::uint8_t& byte : bytes) {
        byte = static_cast<std::uint8_t>(between(random, 0, 255));
    }
    return bytes;
}

}  // namespace bus_fuzzer
