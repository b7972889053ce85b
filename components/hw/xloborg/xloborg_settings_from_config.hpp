#pragma once
// Reads the XLoBorg driver's keys: [xloborg] in docs/configuration.md.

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
