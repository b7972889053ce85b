#include "chips/register_io.hpp"

namespace diddy::hw {

RegisterDevice::RegisterDevice(I2cBus& bus, uint8_t address, std::string chip)
    : bus_(bus), address_(address), label_(chip + " at " + hex_byte(address) + " on " + bus.name()) {}

IoResult RegisterDevice::write_register(uint8_t reg, uint8_t value, const char* step) {
    const uint8_t bytes[2] = {reg, value};
    return failed(bus_.write(address_, bytes), step);
}

IoResult RegisterDevice::read_registers(uint8_t first, std::span<uint8_t> into, const char* step) {
    const uint8_t reg[1] = {first};
    return failed(bus_.write_read(address_, reg, into), step);
}

IoResult RegisterDevice::failed(int error, const char* step) const {
    if (error == 0) return std::nullopt;
    return IoError{error, std::string(step) + " of the " + label_};
}

}  // namespace diddy::hw
