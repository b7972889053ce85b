#pragma once
// A device on a FakeI2cBus: it sees the transactions addressed to it, as a chip does, and the
// time the bus gives it (the fake world's or a test's clock, in microseconds).
//
// A transaction a real device would not acknowledge (a board in the middle of a brownout
// reset) returns an errno value instead of 0, as i2c-dev would.

#include <cstdint>
#include <span>

namespace diddy::hw::fakes {

class FakeI2cDevice {
public:
    virtual ~FakeI2cDevice() = default;

    virtual int on_write(std::span<const uint8_t> bytes, int64_t now_us) = 0;
    virtual int on_read(std::span<uint8_t> into, int64_t now_us) = 0;
    // A write and a read joined by a repeated start. By default, the two in a row.
    virtual int on_write_read(std::span<const uint8_t> bytes, std::span<uint8_t> into, int64_t now_us) {
        const int written = on_write(bytes, now_us);
        return written != 0 ? written : on_read(into, now_us);
    }
    // Time passes with no transaction: what the device does on its own (a failsafe timing out).
    virtual void advance(int64_t /*now_us*/) {}
};

}  // namespace diddy::hw::fakes
