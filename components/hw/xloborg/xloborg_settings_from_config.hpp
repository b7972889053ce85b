#pragma once
// The XLoBorg driver's keys (docs/hardware.md lists them):
//   bus = "/dev/i2c-1", accel_address = 0x1C, mag_address = 0x0E
//   rate_hz = 100                    how often both chips are read and their new data published
//   accel_range_g = 2                2, 4 or 8
//   accel_rate_hz = 100              the chip's output rate: 800, 400, 200, 100, 50, 12.5, 6.25, 1.56
//   accel_oversampling = "high_resolution"   normal, low_noise_low_power, high_resolution, low_power
//   accel_low_noise = false          LNOISE (2 g and 4 g only)
//   mag_rate_hz = 80, mag_oversampling = 16  output rate 80 / 2^(DR + OS) at 16, 32, 64, 128 times
//   accel_axes = ["+x", "+y", "+z"], mag_axes = ["+x", "+y", "+z"]   chip axes onto the body's
//                                    (x forward, y left, z up)
//   temperature_offset_c = 0.0       added to the MAG3110's uncalibrated die temperature
//   accel_sensor = "xloborg_mma8452q", mag_sensor = "xloborg_mag3110"   the samples' `sensor`
//   retry_first_ms = 100, retry_max_ms = 2000   after an I/O error

#include "boards/xloborg.hpp"

#include <diddy/config.hpp>

#include <cstdint>
#include <string>

namespace diddy::hw {

struct XloborgComponentSettings {
    XloborgSettings chips;
    std::string bus;
    double rate_hz = 100.0;
    std::string accel_sensor = "xloborg_mma8452q";
    std::string mag_sensor = "xloborg_mag3110";
    int64_t retry_first_us = 100'000;
    int64_t retry_max_us = 2'000'000;
};

XloborgComponentSettings xloborg_settings_from_config(const Config& config);

}  // namespace diddy::hw
