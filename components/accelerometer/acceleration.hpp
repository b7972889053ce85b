#pragma once
// The accelerometer's conversion: a raw acceleration (m/s^2, body frame: x forward, y left, z
// up) less its offset, and whether the robot is breaking (x below breaking_below_mps2). The
// component and the benchmark's in-process loop (bench/limit) take it from here.

#include <array>
#include <optional>

namespace diddy::accelerometer {

struct AccelerometerSettings {  // [accelerometer] in docs/configuration.md; these are its defaults
    std::array<double, 3> offset_mps2 = {0.0, 0.0, 0.0};
    double breaking_below_mps2 = -0.005;
};

struct Acceleration {
    double x = 0, y = 0, z = 0;  // m/s^2, offset removed
    double breaking = 0;         // 1 while the robot decelerates, else 0
};

// None when a component is not finite.
std::optional<Acceleration> acceleration_of(const double (&raw_mps2)[3], const AccelerometerSettings& settings);

}  // namespace diddy::accelerometer
