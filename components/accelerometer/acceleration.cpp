#include "acceleration.hpp"

#include <cmath>

namespace diddy::accelerometer {

std::optional<Acceleration> acceleration_of(const double (&raw_mps2)[3], const AccelerometerSettings& settings) {
    Acceleration acceleration;
    acceleration.x = raw_mps2[0] - settings.offset_mps2[0];
    acceleration.y = raw_mps2[1] - settings.offset_mps2[1];
    acceleration.z = raw_mps2[2] - settings.offset_mps2[2];
    if (!std::isfinite(acceleration.x) || !std::isfinite(acceleration.y) || !std::isfinite(acceleration.z)) {
        return std::nullopt;
    }
    acceleration.breaking = acceleration.x < settings.breaking_below_mps2 ? 1.0 : 0.0;
    return acceleration;
}

}  // namespace diddy::accelerometer
