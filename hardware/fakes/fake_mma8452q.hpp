#pragma once
// The NXP MMA8452Q accelerometer of the XLoBorg (address 0x1C), at register level: WHO_AM_I
// 0x0D = 0x2A; STATUS 0x00 (ZYXDR bit 3, XDR/YDR/ZDR bits 0-2 and their overwrite flags; an
// axis's flags clear when its MSB is read, ZYXDR when all three are); OUT_X_MSB 0x01 ..
// OUT_Z_LSB 0x06 (12 bits left-justified, two's complement; with CTRL_REG1's F_READ only the
// MSBs, and the auto-increment skips the LSBs); SYSMOD 0x0B; XYZ_DATA_CFG 0x0E (range 2, 4 or
// 8 g); CTRL_REG1 0x2A (data rate bits 5:3, LNOISE bit 2, F_READ bit 1, ACTIVE bit 0);
// CTRL_REG2 0x2B (RST bit 6, MODS bits 1:0). As on the chip, registers can be written only in
// standby: while ACTIVE only CTRL_REG1's ACTIVE bit and CTRL_REG2's RST take effect, and any
// other write is acknowledged and ignored. The outputs update only while ACTIVE, at the data
// rate, in the bus's time. A register address is written first; a write goes on to the next
// registers, a read goes on from it, auto-incrementing. docs/hardware-fakes.md says what the
// fake does not model (the event functions, interrupts, sleep, the high-pass filter).

#include "fakes/fake_register_chip.hpp"

#include <array>
#include <cstdint>

namespace diddy::hw::fakes {

class FakeMma8452q final : public FakeRegisterChip {
public:
    static constexpr uint8_t default_address = 0x1C;
    static constexpr double standard_gravity_mps2 = 9.80665;

    FakeMma8452q();  // powered on: the reset values, in standby


    // What the chip feels, body frame, m/s^2 (at rest: [0, 0, +9.80665]). The next output
    // update quantises it at the configured range, rounding to the nearest count and
    // saturating at the range's ends.
    void set_acceleration_mps2(std::array<double, 3> acceleration);

    uint8_t register_value(uint8_t reg) const { return registers_.at(reg); }  // for tests
    bool active() const override;
    // The time between two output updates at CTRL_REG1's data rate.
    int64_t sample_period_us() const override;

private:
    void reset();
    void write_register(uint8_t reg, uint8_t value, int64_t now_us) override;
    uint8_t read_register(uint8_t reg) override;
    uint8_t next_read_address(uint8_t reg) const override;
    void update_outputs(bool samples_lost) override;

    std::array<uint8_t, 0x32> registers_{};
    std::array<double, 3> acceleration_{0.0, 0.0, standard_gravity_mps2};
};

}  // namespace diddy::hw::fakes
