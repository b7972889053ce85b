#include "sensor_noise.hpp"

namespace diddy::simulator {

std::optional<Eigen::Vector3d> SensorNoise::corrupt(const Eigen::Vector3d& truth, std::mt19937_64& random) const {
    // Fresh distributions each time: no state cached in them, so the generator alone is the state.
    const bool dropped = std::uniform_real_distribution<double>(0.0, 1.0)(random) < parameters_.dropout;
    Eigen::Vector3d reading = truth + parameters_.bias;
    if (parameters_.stddev > 0.0) {
        for (int axis = 0; axis < 3; ++axis) {
            reading[axis] += std::normal_distribution<double>(0.0, parameters_.stddev)(random);
        }
    }
    if (dropped) {
        return std::nullopt;
    }
    return reading;
}

}  // namespace diddy::simulator
