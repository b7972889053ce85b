#pragma once
// Measurements as the magnetometer and accelerometer components publish them.

#include "estimate.hpp"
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

// An estimate at (x, y) facing bearing_deg, at velocity_mps: what the navigator decides from.
inline diddy::pathfinder::Estimate estimate_at(double x, double y, double bearing_deg, double velocity_mps = 0.0) {
    diddy::pathfinder::Estimate estimate;
    estimate.x = x;
    estimate.y = y;
    estimate.bearing_deg = bearing_deg;
    estimate.velocity_mps = velocity_mps;
    return estimate;
}

// Bit for bit, so that -0.0 != 0.0 and the last ulp counts.
inline bool same_bits(double a, double b) { return std::bit_cast<uint64_t>(a) == std::bit_cast<uint64_t>(b); }

}  // namespace test
