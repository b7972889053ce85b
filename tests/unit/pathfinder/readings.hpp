#pragma once
// Measurements as the magnetometer and accelerometer components publish them.

#include "measurement.hpp"

#include <bit>
#include <cstdint>
#include <string>

namespace test {

inline diddy::pathfinder::Reading magnetometer(int64_t utime, double bearing_deg) {
    return {utime, "magnetometer", 0, {{"bearing", bearing_deg}}};
}

inline diddy::pathfinder::Reading accelerometer(int64_t utime, double x, double breaking = 0.0) {
    return {utime, "accelerometer", 0, {{"x", x}, {"y", 0.0}, {"z", 9.81}, {"breaking", breaking}}};
}

inline diddy::pathfinder::Sample bearing_sample(int64_t utime, double bearing_deg) {
    return {utime, bearing_deg, std::nullopt};
}

inline diddy::pathfinder::Sample acceleration_sample(int64_t utime, double x) {
    return {utime, std::nullopt, x};
}

// Bit for bit, so that -0.0 != 0.0 and the last ulp counts.
inline bool same_bits(double a, double b) { return std::bit_cast<uint64_t>(a) == std::bit_cast<uint64_t>(b); }

}  // namespace test
