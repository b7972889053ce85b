#pragma once
// The keys every I2C driver has, read the same way: `bus` (or "fake:NAME", a fake world's bus
// in the same host) and a 7-bit address (docs/configuration.md, the hardware drivers).

#include <diddy/config.hpp>

#include <cstdint>
#include <string>

namespace diddy::hw {

inline constexpr const char* default_bus = "/dev/i2c-1";  // a Raspberry Pi 2 or later

std::string bus_from_config(const Config& config);
uint8_t address_from_config(const Config& config, const std::string& key, uint8_t fallback);

}  // namespace diddy::hw
