#include "chips/mma8452q.hpp"

#include <cmath>

namespace diddy::hw {
namespace {

// Register addresses and bits of the MMA8452Q datasheet.
constexpr uint8_t status_reg = 0x00;
constexpr uint8_t who_am_i_reg = 0x0D;
constexpr uint8_t xyz_data_cfg_reg = 0x0E;
constexpr uint8_t ctrl_reg1 = 0x2A;
constexpr uint8_t ctrl_reg2 = 0x2B;
constexpr uint8_t active_bit = 0x01;
constexpr uint8_t lnoise_bit = 0x04;
constexpr double standard_gravity = 9.80665;

constexpr std::array<double, 8> data_rates_hz{800.0, 400.0, 200.0, 100.0, 50.0, 12.5, 6.25, 1.56};
constexpr std::array<const char*, 4> oversampling_modes{"normal", "low_noise_low_power", "high_resolution", "low_power"};

int rate_code(double hz) {
    for (std::size_t code = 0; code < data_rates_hz.size(); ++code) {
        if (std::abs(data_rates_hz[code] - hz) < 0.01) return static_cast<int>(code);
    }
    return -1;
}

int oversampling_code(const std::string& mode) {
    for (std::size_t code = 0; code < oversampling_modes.size(); ++code) {
        if (mode == oversampling_modes[code]) return static_cast<int>(code);
    }
    return -1;
}

int range_code(int range_g) { return range_g == 2 ? 0 : range_g == 4 ? 1 : range_g == 8 ? 2 : -1; }

}  // namespace

std::string invalid(const Mma8452qSettings& settings) {
    if (range_code(settings.range_g) < 0) {
        return "accel_range_g = " + std::to_string(settings.range_g) + ": expected 2, 4 or 8";
    }
    if (rate_code(settings.data_rate_hz) < 0) {
        return "accel_rate_hz = " + std::to_string(settings.data_rate_hz) +
               ": expected one of the chip's rates 800, 400, 200, 100, 50, 12.5, 6.25, 1.56";
    }
    if (oversampling_code(settings.oversampling) < 0) {
        return "accel_oversampling = \"" + settings.oversampling +
               "\": expected \"normal\", \"low_noise_low_power\", \"high_resolution\" or \"low_power\"";
    }
    if (settings.low_noise && settings.range_g == 8) {
        return "accel_low_noise = true works only at 2 g and 4 g (the chip's LNOISE mode): set accel_range_g = 4 "
               "or accel_low_noise = false";
    }
    return "";
}

int16_t mma8452q_counts(uint8_t msb, uint8_t lsb) {
    // Left-justified: the 12 bits are the top of a big-endian 16-bit word; the arithmetic
    // shift keeps the sign.
    return static_cast<int16_t>(static_cast<int16_t>((msb << 8) | lsb) >> 4);
}

double mma8452q_mps2(int counts, int range_g) { return counts * (range_g / 2048.0) * standard_gravity; }

Mma8452q::Mma8452q(I2cBus& bus, uint8_t address, Mma8452qSettings settings)
    : device_(bus, address, "MMA8452Q accelerometer"), settings_(std::move(settings)) {}

IoResult Mma8452q::setup() {
    if (auto failed = device_.expect_register(who_am_i_reg, "WHO_AM_I", who_am_i_value,
                                              "another chip answers there (check accel_address)")) {
        return failed;
    }
    // Every register but CTRL_REG1 takes a value only in standby.
    if (auto failed = device_.write_register(ctrl_reg1, 0x00, "enter standby")) return failed;
    if (auto failed = device_.write_register(xyz_data_cfg_reg, static_cast<uint8_t>(range_code(settings_.range_g)),
                                             "set the range")) {
        return failed;
    }
    if (auto failed = device_.write_register(ctrl_reg2, static_cast<uint8_t>(oversampling_code(settings_.oversampling)),
                                             "set the oversampling")) {
        return failed;
    }
    const uint8_t ctrl1 = static_cast<uint8_t>((rate_code(settings_.data_rate_hz) << 3) |
                                               (settings_.low_noise ? lnoise_bit : 0) | active_bit);
    if (auto failed = device_.write_register(ctrl_reg1, ctrl1, "set the data rate and activate")) return failed;
    return device_.expect_register(ctrl_reg1, "CTRL_REG1", ctrl1, "the chip did not take the configuration");
}

IoResult Mma8452q::read(std::optional<AccelerationSample>& sample) {
    sample.reset();
    std::optional<std::array<uint16_t, 3>> words;
    if (auto failed = device_.read_new_xyz(status_reg, words, "read the acceleration")) return failed;
    if (!words) return std::nullopt;
    AccelerationSample read;
    for (int axis = 0; axis < 3; ++axis) {
        read.counts[axis] = mma8452q_counts(uint8_t((*words)[axis] >> 8), uint8_t((*words)[axis] & 0xFF));
        read.mps2[axis] = mma8452q_mps2(read.counts[axis], settings_.range_g);
    }
    sample = read;
    return std::nullopt;
}

IoResult Mma8452q::standby() { return device_.write_register(ctrl_reg1, 0x00, "enter standby"); }

}  // namespace diddy::hw
