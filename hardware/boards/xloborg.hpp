#pragma once
// PiBorg's XLoBorg: an MMA8452Q accelerometer and a MAG3110 compass on one board. One sample
// reads both (when each has new data), turns the chips' axes into the robot's body frame
// (x forward, y left, z up) by the configured mapping, and reads the compass's die
// temperature once every `temperature_every` samples.

#include "chips/mag3110.hpp"
#include "chips/mma8452q.hpp"

#include <array>
#include <optional>
#include <string>

namespace diddy::hw {

// Body axis i comes from chip axis `from[i]` (0 x, 1 y, 2 z), times `sign[i]`.
struct AxisMap {
    std::array<int, 3> from{0, 1, 2};
    std::array<int, 3> sign{1, 1, 1};

    std::array<double, 3> apply(const std::array<double, 3>& chip) const {
        return {sign[0] * chip[from[0]], sign[1] * chip[from[1]], sign[2] * chip[from[2]]};
    }
};

// ["+x", "+y", "+z"], ["-y", "+x", "+z"]: each chip axis once. nullopt with `why` otherwise.
std::optional<AxisMap> parse_axis_map(const std::array<std::string, 3>& text, std::string& why);

struct XloborgSettings {
    uint8_t accel_address = Mma8452q::default_address;
    uint8_t mag_address = Mag3110::default_address;
    Mma8452qSettings accel;
    Mag3110Settings mag;
    AxisMap accel_axes;
    AxisMap mag_axes;
    double temperature_offset_c = 0.0;  // the MAG3110's die temperature is not calibrated
    int temperature_every = 10;         // samples between die temperature reads
};

struct XloborgSample {
    std::optional<std::array<double, 3>> accel_mps2;  // body frame; absent: no new data
    std::optional<std::array<double, 3>> field_ut;    // body frame
    double temperature_c = 0.0;                       // the last die temperature read
};

class Xloborg {
public:
    Xloborg(I2cBus& bus, XloborgSettings settings);

    // Both chips: WHO_AM_I, standby, configuration, active.
    IoResult setup();
    IoResult read(XloborgSample& sample);
    // Both chips to standby (stop, reload, shutdown: a restart configures them afresh).
    IoResult standby();

    const XloborgSettings& settings() const { return settings_; }

private:
    XloborgSettings settings_;
    Mma8452q accel_;
    Mag3110 mag_;
    int samples_until_temperature_ = 0;
    double temperature_c_ = 0.0;
};

}  // namespace diddy::hw
