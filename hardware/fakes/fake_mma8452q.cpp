#include "fakes/fake_mma8452q.hpp"

#include <algorithm>
#include <cmath>

namespace diddy::hw::fakes {
namespace {

// Register addresses, from the MMA8452Q data sheet's register map.
constexpr uint8_t status_register = 0x00;
constexpr uint8_t out_x_msb = 0x01;
constexpr uint8_t out_z_msb = 0x05;
constexpr uint8_t out_z_lsb = 0x06;
constexpr uint8_t system_mode = 0x0B;
constexpr uint8_t who_am_i = 0x0D;
constexpr uint8_t xyz_data_cfg = 0x0E;
constexpr uint8_t pl_cfg = 0x11;
constexpr uint8_t pl_bf_zcomp = 0x13;
constexpr uint8_t p_l_ths_reg = 0x14;
constexpr uint8_t ctrl_reg1 = 0x2A;
constexpr uint8_t ctrl_reg2 = 0x2B;
constexpr uint8_t last_register = 0x31;  // OFF_Z

constexpr uint8_t device_id = 0x2A;
constexpr uint8_t active_bit = 0x01;          // CTRL_REG1
constexpr uint8_t fast_read_bit = 0x02;       // CTRL_REG1 F_READ
constexpr uint8_t software_reset_bit = 0x40;  // CTRL_REG2 RST
constexpr uint8_t system_mode_wake = 0x01;

// CTRL_REG1 DR (bits 5:3): 800, 400, 200, 100, 50, 12.5, 6.25 and 1.5625 Hz.
constexpr int64_t sample_periods_us[8] = {1'250, 2'500, 5'000, 10'000, 20'000, 80'000, 160'000, 640'000};

// Outputs, status, identity, the event sources and the reserved addresses: a write leaves them.
bool read_only(uint8_t reg) {
    return reg <= 0x0D || reg == 0x10 || reg == 0x16 || (reg >= 0x19 && reg <= 0x1C) || reg == 0x1E ||
           reg == 0x22 || reg > last_register;
}

// XYZ_DATA_CFG FS (bits 1:0): 2, 4, 8 g. The reserved value 3 is taken as 2 g.
int counts_per_g(uint8_t data_config) {
    const int full_scale = data_config & 0x03;
    return full_scale == 3 ? 1024 : 1024 >> full_scale;
}

// The 12-bit count the chip reports for `acceleration_mps2`, in the 16 bits of its MSB and
// LSB registers (left-justified: the low nibble of the LSB is 0).
uint16_t left_justified_count(double acceleration_mps2, int counts_per_g) {
    if (std::isnan(acceleration_mps2)) return 0;
    const double counts = std::round(acceleration_mps2 / FakeMma8452q::standard_gravity_mps2 * counts_per_g);
    const int count = static_cast<int>(std::clamp(counts, -2048.0, 2047.0));
    return static_cast<uint16_t>(count * 16);
}

}  // namespace

FakeMma8452q::FakeMma8452q() : FakeRegisterChip(last_register) { reset(); }

bool FakeMma8452q::active() const { return (registers_[ctrl_reg1] & active_bit) != 0; }

int64_t FakeMma8452q::sample_period_us() const { return sample_periods_us[(registers_[ctrl_reg1] >> 3) & 0x07]; }

void FakeMma8452q::set_acceleration_mps2(std::array<double, 3> acceleration) { acceleration_ = acceleration; }

void FakeMma8452q::reset() {
    registers_.fill(0);
    registers_[who_am_i] = device_id;
    registers_[pl_cfg] = 0x80;
    registers_[pl_bf_zcomp] = 0x44;
    registers_[p_l_ths_reg] = 0x84;
    stop_sampling();
}

void FakeMma8452q::write_register(uint8_t reg, uint8_t value, int64_t now_us) {
    if (reg == ctrl_reg2 && (value & software_reset_bit) != 0) {
        reset();  // the chip's RST bit clears itself once the reset is done
        return;
    }
    if (active()) {
        if (reg == ctrl_reg1 && (value & active_bit) == 0) {
            registers_[ctrl_reg1] &= uint8_t(~active_bit);
            registers_[system_mode] = 0;
        }
        return;
    }
    if (read_only(reg)) return;
    registers_[reg] = value;
    if (reg == ctrl_reg1 && (value & active_bit) != 0) {
        registers_[system_mode] = system_mode_wake;
        start_sampling(now_us);
    }
}

uint8_t FakeMma8452q::read_register(uint8_t reg) {
    if (reg > last_register) return 0;
    const uint8_t value = registers_[reg];
    note_read(registers_, reg);
    return value;
}

// The data sheet's auto-increment: STATUS and the outputs form a ring back to STATUS; F_READ
// skips the LSBs.
uint8_t FakeMma8452q::next_read_address(uint8_t reg) const {
    const bool fast_read = (registers_[ctrl_reg1] & fast_read_bit) != 0;
    if (fast_read && reg == out_z_msb) return status_register;
    if (fast_read && reg >= out_x_msb && reg < out_z_msb && (reg - out_x_msb) % 2 == 0) return reg + 2;
    if (reg == out_z_lsb || reg >= last_register) return status_register;
    return reg + 1;
}

void FakeMma8452q::update_outputs(bool samples_lost) {
    const int counts = counts_per_g(registers_[xyz_data_cfg]);
    std::array<uint16_t, 3> outputs{};
    for (int axis = 0; axis < 3; ++axis) outputs[axis] = left_justified_count(acceleration_[axis], counts);
    store_sample(registers_, outputs, samples_lost);
}

}  // namespace diddy::hw::fakes
