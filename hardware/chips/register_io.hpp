#pragma once
// Register access as the XLoBorg's chips want it: a write of [register, value] to set one, and
// a write of the register address joined by a repeated start to the read of what follows.

#include "i2c/io_error.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>

namespace diddy::hw {

class RegisterDevice {
public:
    // `label` names the device in errors: "MMA8452Q at 0x1C on /dev/i2c-1".
    RegisterDevice(I2cBus& bus, uint8_t address, std::string chip);

    IoResult write_register(uint8_t reg, uint8_t value, const char* step);
    IoResult read_registers(uint8_t first, std::span<uint8_t> into, const char* step);
    // Reads `name` (at reg) and checks it holds `expected`; EPROTO otherwise:
    // "WHO_AM_I of the MMA8452Q accelerometer at 0x1C on /dev/i2c-1 is 0xC4, not 0x2A: <why>".
    // Both chips' data read: the status register (ZYXDR, bit 3: new data on every axis) and
    // the three big-endian output pairs after it, in one read. `words` stays empty when the
    // chip has converted nothing new since the last read.
    IoResult read_new_xyz(uint8_t status_reg, std::optional<std::array<uint16_t, 3>>& words, const char* step);
    IoResult expect_register(uint8_t reg, const char* name, uint8_t expected, const std::string& why);

    I2cBus& bus() { return bus_; }
    uint8_t address() const { return address_; }
    const std::string& label() const { return label_; }

private:
    IoResult failed(int error, const char* step) const;

    I2cBus& bus_;
    const uint8_t address_;
    const std::string label_;
};

}  // namespace diddy::hw
