#include "chips/register_io.hpp"

#include <cerrno>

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

IoResult RegisterDevice::read_new_xyz(uint8_t status_reg, std::optional<std::array<uint16_t, 3>>& words,
                                      const char* step) {
    constexpr uint8_t zyxdr_bit = 0x08;
    words.reset();
    uint8_t bytes[7];
    if (auto failed = read_registers(status_reg, bytes, step)) return failed;
    if ((bytes[0] & zyxdr_bit) == 0) return std::nullopt;
    words.emplace();
    for (int axis = 0; axis < 3; ++axis) {
        (*words)[axis] = static_cast<uint16_t>((bytes[1 + 2 * axis] << 8) | bytes[2 + 2 * axis]);
    }
    return std::nullopt;
}

IoResult RegisterDevice::expect_register(uint8_t reg, const char* name, uint8_t expected, const std::string& why) {
    uint8_t value = 0;
    const std::string step = std::string("read ") + name;
    if (auto failed = read_registers(reg, {&value, 1}, step.c_str())) return failed;
    if (value == expected) return std::nullopt;
    return IoError{EPROTO, std::string(name) + " of the " + label_ + " is " + hex_byte(value) + ", not " +
                               hex_byte(expected) + ": " + why};
}

IoResult RegisterDevice::failed(int error, const char* step) const {
    if (error == 0) return std::nullopt;
    return IoError{error, std::string(step) + " of the " + label_};
}

}  // namespace diddy::hw
