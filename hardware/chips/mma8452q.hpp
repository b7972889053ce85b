#pragma once
// The XLoBorg's accelerometer, the NXP MMA8452Q: checked by its WHO_AM_I (0x2A), configured in
// standby, then read at full 12-bit resolution (PiBorg's library uses the 8-bit fast read,
// 16 times coarser: 64 counts per g at 2 g).

#include "chips/register_io.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <string>

namespace diddy::hw {

struct Mma8452qSettings {
    int range_g = 2;                       // 2, 4 or 8
    double data_rate_hz = 100.0;           // 800, 400, 200, 100, 50, 12.5, 6.25 or 1.56
    std::string oversampling = "high_resolution";  // CTRL_REG2 MODS: normal, low_noise_low_power, high_resolution, low_power
    bool low_noise = false;                // CTRL_REG1 LNOISE (2 g and 4 g only)
};

// Empty, or what is wrong with the settings and what is allowed.
std::string invalid(const Mma8452qSettings& settings);

// The 12-bit two's complement value of an output register pair (left-justified).
int16_t mma8452q_counts(uint8_t msb, uint8_t lsb);
// Counts at range_g to m/s^2: 2048 counts span the range (1024 counts per g at 2 g).
double mma8452q_mps2(int counts, int range_g);

struct AccelerationSample {
    std::array<int16_t, 3> counts;
    std::array<double, 3> mps2;  // chip axes
};

class Mma8452q {
public:
    static constexpr uint8_t default_address = 0x1C;
    static constexpr uint8_t who_am_i_value = 0x2A;

    Mma8452q(I2cBus& bus, uint8_t address, Mma8452qSettings settings);

    // WHO_AM_I, standby, range, oversampling, data rate, active. A wrong ID is EPROTO.
    IoResult setup();
    // STATUS and the three outputs in one read; no sample when the chip has no new data.
    IoResult read(std::optional<AccelerationSample>& sample);
    // Standby: the chip stops converting (on stop, so a restart configures it afresh).
    IoResult standby();

    const RegisterDevice& device() const { return device_; }

private:
    RegisterDevice device_;
    const Mma8452qSettings settings_;
};

}  // namespace diddy::hw
