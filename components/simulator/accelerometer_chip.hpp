#pragma once
// What the XLoBorg's accelerometer, an NXP MMA8452Q, does to the acceleration it measures
// (docs/simulator-sensors.md has the figures and their sources):
//
//   noise      white, its density in µg/√Hz over a bandwidth of half the output data rate
//              (the chip's low-pass filter), so the per-sample standard deviation is
//              density * sqrt(rate / 2)
//   output     12 bits, two's complement: 2048 / range_g counts per g (1024 at 2 g, 512 at
//              4 g, 256 at 8 g), -2048 to 2047 counts, so it clamps at -range and one count
//              below +range
//
// The chip's g is standard gravity, as the driver converts its counts (hardware/chips/mma8452q.cpp).

#include "accelerometer_model.hpp"

#include <Eigen/Core>

namespace diddy::simulator {

inline constexpr int accel_counts_full_scale = 2048;  // 12 bits signed: -2048 .. 2047

// 2, 4 and 8 are the chip's ranges; 0 is no quantisation.
constexpr bool valid_accel_range_g(int range_g) { return range_g == 0 || range_g == 2 || range_g == 4 || range_g == 8; }

constexpr double accel_counts_per_g(int range_g) { return static_cast<double>(accel_counts_full_scale) / range_g; }

// The per-sample standard deviation, in m/s², of a noise density in µg/√Hz at an output data
// rate in Hz.
double accel_noise_sd_mps2(double density_ug, double rate_hz);

// m/s² on the chip's count grid at range_g (2, 4 or 8), rounded to the nearest count and
// clamped; range_g 0 leaves it as it is.
Eigen::Vector3d quantise_acceleration_mps2(const Eigen::Vector3d& mps2, int range_g);

inline Eigen::Vector3d milli_g_to_mps2(const Eigen::Vector3d& milli_g) {
    return milli_g * (standard_gravity_mps2 / 1000.0);
}

}  // namespace diddy::simulator
