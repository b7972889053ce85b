#pragma once
// The XLoBorg's compass, the NXP MAG3110: checked by its WHO_AM_I (0xC4), configured in
// standby, read as raw 16-bit field values (the chip's own offset registers stay unused: the
// magnetometer component subtracts the calibrated hard-iron offset) and its die temperature.

#include "chips/register_io.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <string>

namespace diddy::hw {

struct Mag3110Settings {
    double data_rate_hz = 80.0;  // output rate: 80 / 2^(DR + OS) Hz, from 80 down to 0.08
    int oversampling = 16;       // 16, 32, 64 or 128 (PiBorg's library: 10 Hz at 128)
};

// Empty, or what is wrong and which rates the oversampling allows.
std::string invalid(const Mag3110Settings& settings);

inline constexpr double mag3110_ut_per_count = 0.1;

struct FieldSample {
    std::array<int16_t, 3> counts;
    std::array<double, 3> ut;  // chip axes
};

class Mag3110 {
public:
    static constexpr uint8_t default_address = 0x0E;
    static constexpr uint8_t who_am_i_value = 0xC4;

    Mag3110(I2cBus& bus, uint8_t address, Mag3110Settings settings);

    IoResult setup();
    // DR_STATUS and the three outputs in one read; no sample when there is no new data.
    IoResult read(std::optional<FieldSample>& sample);
    // DIE_TEMP: 1 degC per count, not calibrated at the factory (add an offset).
    IoResult read_die_temperature(int8_t& celsius);
    IoResult standby();

    const RegisterDevice& device() const { return device_; }

private:
    RegisterDevice device_;
    const Mag3110Settings settings_;
};

}  // namespace diddy::hw
