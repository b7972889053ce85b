#include "chips/mag3110.hpp"

#include <cmath>
#include <cstdio>

namespace diddy::hw {
namespace {

constexpr uint8_t dr_status_reg = 0x00;
constexpr uint8_t who_am_i_reg = 0x07;
constexpr uint8_t die_temp_reg = 0x0F;
constexpr uint8_t ctrl_reg1 = 0x10;
constexpr uint8_t ctrl_reg2 = 0x11;
constexpr uint8_t active_bit = 0x01;
constexpr uint8_t auto_mrst_en = 0x80;  // reset the sensor before each conversion: no drift after a strong field
constexpr uint8_t raw_bit = 0x20;       // outputs without the chip's user offsets

int oversampling_code(int oversampling) {
    switch (oversampling) {
        case 16: return 0;
        case 32: return 1;
        case 64: return 2;
        case 128: return 3;
        default: return -1;
    }
}

// DR for the rate at this oversampling: rate = 80 / 2^(DR + OS), DR 0..7; -1 when none.
int rate_code(double hz, int os_code) {
    for (int dr = 0; dr < 8; ++dr) {
        const double rate = 80.0 / std::ldexp(1.0, dr + os_code);
        if (std::abs(rate - hz) < rate * 0.02) return dr;
    }
    return -1;
}

std::string rates_at(int os_code) {
    std::string rates;
    for (int dr = 0; dr < 8; ++dr) {
        char text[16];
        std::snprintf(text, sizeof text, "%s%g", dr == 0 ? "" : ", ", 80.0 / std::ldexp(1.0, dr + os_code));
        rates += text;
    }
    return rates;
}

}  // namespace

std::string invalid(const Mag3110Settings& settings) {
    const int os = oversampling_code(settings.oversampling);
    if (os < 0) return "mag_oversampling = " + std::to_string(settings.oversampling) + ": expected 16, 32, 64 or 128";
    if (rate_code(settings.data_rate_hz, os) < 0) {
        char rate[32];
        std::snprintf(rate, sizeof rate, "%g", settings.data_rate_hz);
        return std::string("mag_rate_hz = ") + rate + ": at mag_oversampling = " +
               std::to_string(settings.oversampling) + " the MAG3110 runs at " + rates_at(os) + " Hz";
    }
    return "";
}

Mag3110::Mag3110(I2cBus& bus, uint8_t address, Mag3110Settings settings)
    : device_(bus, address, "MAG3110 magnetometer"), settings_(settings) {}

IoResult Mag3110::setup() {
    if (auto failed = device_.expect_register(who_am_i_reg, "WHO_AM_I", who_am_i_value,
                                              "another chip answers there (check mag_address)")) {
        return failed;
    }
    if (auto failed = device_.write_register(ctrl_reg1, 0x00, "enter standby")) return failed;
    if (auto failed = device_.write_register(ctrl_reg2, auto_mrst_en | raw_bit, "set raw output")) return failed;
    const int os = oversampling_code(settings_.oversampling);
    const uint8_t ctrl1 =
        static_cast<uint8_t>(((rate_code(settings_.data_rate_hz, os) << 2 | os) << 3) | active_bit);
    if (auto failed = device_.write_register(ctrl_reg1, ctrl1, "set the rate and activate")) return failed;
    return device_.expect_register(ctrl_reg1, "CTRL_REG1", ctrl1, "the chip did not take the configuration");
}

IoResult Mag3110::read(std::optional<FieldSample>& sample) {
    sample.reset();
    std::optional<std::array<uint16_t, 3>> words;
    if (auto failed = device_.read_new_xyz(dr_status_reg, words, "read the field")) return failed;
    if (!words) return std::nullopt;
    FieldSample read;
    for (int axis = 0; axis < 3; ++axis) {
        read.counts[axis] = static_cast<int16_t>((*words)[axis]);
        read.ut[axis] = read.counts[axis] * mag3110_ut_per_count;
    }
    sample = read;
    return std::nullopt;
}

IoResult Mag3110::read_die_temperature(int8_t& celsius) {
    uint8_t value = 0;
    if (auto failed = device_.read_registers(die_temp_reg, {&value, 1}, "read DIE_TEMP")) return failed;
    celsius = static_cast<int8_t>(value);
    return std::nullopt;
}

IoResult Mag3110::standby() { return device_.write_register(ctrl_reg1, 0x00, "enter standby"); }

}  // namespace diddy::hw
