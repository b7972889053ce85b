#include "bus_from_config.hpp"

namespace diddy::hw {

std::string bus_from_config(const Config& config) { return config.get<std::string>("bus", default_bus); }

uint8_t address_from_config(const Config& config, const std::string& key, uint8_t fallback) {
    // The 7-bit addresses a device may have: 0x00-0x02 and 0x78-0x7F are reserved.
    return static_cast<uint8_t>(config.get<int64_t>(key, fallback, between(0x03, 0x77)));
}

}  // namespace diddy::hw
