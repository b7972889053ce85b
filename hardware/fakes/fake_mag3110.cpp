#include "fakes/fake_mag3110.hpp"

#include <algorithm>
#include <cmath>

namespace diddy::hw::fakes {
namespace {

// Register addresses, from the MAG3110 data sheet's register map.
constexpr uint8_t status_register = 0x00;  // DR_STATUS
constexpr uint8_t out_x_msb = 0x01;
constexpr uint8_t out_z_msb = 0x05;
constexpr uint8_t who_am_i = 0x07;
constexpr uint8_t system_mode = 0x08;
constexpr uint8_t offset_x_msb = 0x09;
constexpr uint8_t offset_z_lsb = 0x0E;
constexpr uint8_t die_temperature = 0x0F;
constexpr uint8_t ctrl_reg1 = 0x10;
constexpr uint8_t ctrl_reg2 = 0x11;
constexpr uint8_t last_register = ctrl_reg2;

constexpr uint8_t device_id = 0xC4;
constexpr uint8_t active_bit = 0x01;        // CTRL_REG1 AC
constexpr uint8_t trigger_bit = 0x02;       // CTRL_REG1 TM
constexpr uint8_t fast_read_bit = 0x04;     // CTRL_REG1 FR
constexpr uint8_t raw_bit = 0x20;           // CTRL_REG2 RAW
constexpr uint8_t sensor_reset_bit = 0x10;  // CTRL_REG2 MAG_RST
constexpr uint8_t system_mode_active_raw = 0x01;
constexpr uint8_t system_mode_active_corrected = 0x02;

constexpr int full_scale_counts = 10'000;  // +-1000 uT at 0.1 uT per count

// The sensor's reading of `field_ut` in counts, saturated at its range.
int sensed_counts(double field_ut) {
    if (std::isnan(field_ut)) return 0;
    return static_cast<int>(std::clamp(std::round(field_ut * 10.0), double(-full_scale_counts), double(full_scale_counts)));
}

int16_t big_endian_pair(uint8_t msb, uint8_t lsb) { return static_cast<int16_t>(uint16_t(msb << 8 | lsb)); }

}  // namespace

FakeMag3110::FakeMag3110() : FakeRegisterChip(last_register) { registers_[who_am_i] = device_id; }

bool FakeMag3110::active() const { return (registers_[ctrl_reg1] & active_bit) != 0; }

// DR (bits 7:5) halves the ADC's 1280 Hz per step and OS (bits 4:3) the output rate again for
// 16, 32, 64 or 128 times oversampling: 80 Hz / 2^(DR + OS), the data sheet's table.
int64_t FakeMag3110::sample_period_us() const {
    const int rate_code = registers_[ctrl_reg1] >> 5;
    const int oversampling_code = (registers_[ctrl_reg1] >> 3) & 0x03;
    return int64_t{12'500} << (rate_code + oversampling_code);
}

void FakeMag3110::set_field_ut(std::array<double, 3> field) { field_ = field; }

void FakeMag3110::set_die_temperature_c(double celsius) { temperature_c_ = celsius; }

void FakeMag3110::write_register(uint8_t reg, uint8_t value, int64_t now_us) {
    if (reg == ctrl_reg1) {
        if (active()) {
            // While active only AC changes; the rest of CTRL_REG1 waits for standby.
            if ((value & active_bit) == 0) registers_[ctrl_reg1] &= uint8_t(~active_bit);
        } else {
            registers_[ctrl_reg1] = value & uint8_t(~trigger_bit);  // TM clears itself
            if ((value & active_bit) != 0) {
                start_sampling(now_us);
            } else if ((value & trigger_bit) != 0) {
                update_outputs(false);  // a triggered measurement, ready at once
            }
        }
        update_system_mode();
    } else if (reg == ctrl_reg2) {
        registers_[ctrl_reg2] = value & uint8_t(~sensor_reset_bit);  // MAG_RST clears itself
        update_system_mode();
    } else if (reg >= offset_x_msb && reg <= offset_z_lsb) {
        // Each offset is 15 bits, shifted left by one: an LSB's bit 0 is not stored.
        const bool an_lsb = (reg - offset_x_msb) % 2 == 1;
        registers_[reg] = an_lsb ? value & uint8_t(0xFE) : value;
    }
    // Everything else is read-only: the write is acknowledged and changes nothing.
}

uint8_t FakeMag3110::read_register(uint8_t reg) {
    if (reg > last_register) return 0;
    const uint8_t value = registers_[reg];
    note_read(registers_, reg);
    return value;
}

// The data sheet's auto-increment: one register on, FR skipping the LSBs (OUT_Z_MSB goes on to
// WHO_AM_I); after CTRL_REG2, back to DR_STATUS.
uint8_t FakeMag3110::next_read_address(uint8_t reg) const {
    const bool fast_read = (registers_[ctrl_reg1] & fast_read_bit) != 0;
    const bool an_output_msb = reg >= out_x_msb && reg <= out_z_msb && (reg - out_x_msb) % 2 == 0;
    if (fast_read && an_output_msb) return reg + 2;
    if (reg >= last_register) return status_register;
    return reg + 1;
}

void FakeMag3110::update_system_mode() {
    if (!active()) {
        registers_[system_mode] = 0;
    } else {
        const bool raw = (registers_[ctrl_reg2] & raw_bit) != 0;
        registers_[system_mode] = raw ? system_mode_active_raw : system_mode_active_corrected;
    }
}

void FakeMag3110::update_outputs(bool samples_lost) {
    const bool raw = (registers_[ctrl_reg2] & raw_bit) != 0;
    std::array<uint16_t, 3> outputs{};
    for (int axis = 0; axis < 3; ++axis) {
        const int offset_msb = offset_x_msb + 2 * axis;
        const int user_offset = big_endian_pair(registers_[offset_msb], registers_[offset_msb + 1]) >> 1;
        const int sensed = sensed_counts(field_[axis]);
        outputs[axis] = static_cast<uint16_t>(std::clamp(raw ? sensed : sensed - user_offset, -32768, 32767));
    }
    store_sample(registers_, outputs, samples_lost);
    const double celsius = std::isnan(temperature_c_) ? 0.0 : std::round(temperature_c_);
    registers_[die_temperature] = static_cast<uint8_t>(static_cast<int8_t>(std::clamp(celsius, -128.0, 127.0)));
}

}  // namespace diddy::hw::fakes
