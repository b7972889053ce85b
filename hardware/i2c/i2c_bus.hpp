#pragma once
// The one interface every hardware driver talks I2C through. Two implementations: Linux
// i2c-dev (linux_i2c_bus.hpp, the robot) and the register-level fakes (hardware/fakes/, the
// tests and the fake world). A driver never knows which one it has.
//
// Every call is one bus transaction and returns 0 or an errno value: ENXIO or EREMOTEIO when
// no device acknowledges its address (the Pi's controller gives EREMOTEIO), EIO and the
// others for a bus that failed. Nothing throws: a driver decides what an error means.

#include <cstdint>
#include <span>
#include <string>

namespace diddy::hw {

class I2cBus {
public:
    virtual ~I2cBus() = default;

    // How a user names it: "/dev/i2c-1", "fake:robot".
    virtual const std::string& name() const = 0;

    // START, address+W, the bytes, STOP.
    virtual int write(uint8_t address, std::span<const uint8_t> bytes) = 0;
    // START, address+R, into.size() bytes, STOP.
    virtual int read(uint8_t address, std::span<uint8_t> into) = 0;
    // The bytes, then a repeated START and the read, with no STOP between: how the XLoBorg's
    // chips read a register (the register address is written first).
    virtual int write_read(uint8_t address, std::span<const uint8_t> bytes, std::span<uint8_t> into) = 0;
};

// "Remote I/O error (errno 121)"
std::string errno_text(int error);

}  // namespace diddy::hw
