#pragma once
// The NXP MAG3110 magnetometer of the XLoBorg (address 0x0E), at register level: DR_STATUS
// 0x00 (ZYXDR bit 3, XDR/YDR/ZDR bits 0-2 and their overwrite flags; an axis's flags clear
// when its MSB is read, ZYXDR when all three are); OUT_X_MSB 0x01 .. OUT_Z_LSB 0x06 (signed 16
// bits big-endian, 0.1 uT per count, +-1000 uT); WHO_AM_I 0x07 = 0xC4; SYSMOD 0x08;
// OFF_X_MSB 0x09 .. OFF_Z_LSB 0x0E (user offsets, 15 bits shifted left by one, subtracted
// unless CTRL_REG2's RAW is set); DIE_TEMP 0x0F (signed 8 bits, 1 degC per count); CTRL_REG1
// 0x10 (DR_OS bits 7:3, FR bit 2, TM bit 1, AC bit 0); CTRL_REG2 0x11 (AUTO_MRST_EN 0x80, RAW
// 0x20, MAG_RST 0x10). As on the chip, CTRL_REG1's fields other than AC change only in
// standby, and the outputs update only while active, at the DR_OS rate, in the bus's time.
// With FR, a read auto-increments over the MSBs only. docs/hardware-fakes.md says what the
// fake does not model.

#include "fakes/fake_register_chip.hpp"

#include <array>
#include <cstdint>

namespace diddy::hw::fakes {

class FakeMag3110 final : public FakeRegisterChip {
public:
    static constexpr uint8_t default_address = 0x0E;

    FakeMag3110();  // powered on: the reset values, in standby


    // What the chip's sensing elements see, body frame, uT: the Earth's field plus the
    // robot's own hard-iron field. Quantised to 0.1 uT at the next output update.
    void set_field_ut(std::array<double, 3> field);
    // Read into DIE_TEMP, rounded, at each measurement.
    void set_die_temperature_c(double celsius);

    uint8_t register_value(uint8_t reg) const { return registers_.at(reg); }  // for tests
    bool active() const override;
    // The time between two output updates at CTRL_REG1's DR_OS rate: 12.5 ms (80 Hz) .. 12.8 s.
    int64_t sample_period_us() const override;

private:
    void write_register(uint8_t reg, uint8_t value, int64_t now_us) override;
    uint8_t read_register(uint8_t reg) override;
    uint8_t next_read_address(uint8_t reg) const override;
    void update_system_mode();
    void update_outputs(bool samples_lost) override;

    std::array<uint8_t, 0x12> registers_{};
    std::array<double, 3> field_{0.0, 0.0, 0.0};
    double temperature_c_ = 20.0;
};

}  // namespace diddy::hw::fakes
