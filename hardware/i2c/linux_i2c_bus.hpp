#pragma once
// I2C through Linux i2c-dev (/dev/i2c-1 on a Raspberry Pi 2 or later). Each call is one
// ioctl(I2C_RDWR) with one or two messages, so a write and the read after it are separate
// transactions where the protocol wants that (PiBorg's boards since 2017) and one transaction
// with a repeated start where it wants that (write_read: the XLoBorg's chips).

#include "i2c/i2c_bus.hpp"

#include <memory>
#include <string>

namespace diddy::hw {

class LinuxI2cBus final : public I2cBus {
public:
    // Throws std::runtime_error naming the device and the fix (raspi-config, group i2c).
    explicit LinuxI2cBus(std::string device);
    ~LinuxI2cBus() override;
    LinuxI2cBus(const LinuxI2cBus&) = delete;
    LinuxI2cBus& operator=(const LinuxI2cBus&) = delete;

    const std::string& name() const override { return device_; }
    int write(uint8_t address, std::span<const uint8_t> bytes) override;
    int read(uint8_t address, std::span<uint8_t> into) override;
    int write_read(uint8_t address, std::span<const uint8_t> bytes, std::span<uint8_t> into) override;

private:
    const std::string device_;
    int fd_ = -1;
};

}  // namespace diddy::hw
