#pragma once
// Ids that must differ between runs and between processes (a sensor's session, a request's
// id, a whiteboard's identity): 63 random bits, drawn from the system's random device
// (four of its 32-bit draws seed the generator, so every one of the 2^63 ids can come).

#include <cstdint>
#include <random>

namespace diddy {

inline int64_t random_id() {
    std::random_device device;
    std::seed_seq seed{device(), device(), device(), device()};
    std::mt19937_64 generator(seed);
    return static_cast<int64_t>(generator() >> 1);
}

}  // namespace diddy
