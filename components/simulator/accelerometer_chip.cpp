#include "accelerometer_chip.hpp"

#include <algorithm>
#include <cmath>

namespace diddy::simulator {

double accel_noise_sd_mps2(double density_ug, double rate_hz) {
    const double bandwidth_hz = rate_hz / 2.0;
    return density_ug * 1e-6 * standard_gravity_mps2 * std::sqrt(bandwidth_hz);
}

Eigen::Vector3d quantise_acceleration_mps2(const Eigen::Vector3d& mps2, int range_g) {
    if (range_g == 0) {
        return mps2;
    }
    const double counts_per_mps2 = accel_counts_per_g(range_g) / standard_gravity_mps2;
    Eigen::Vector3d out;
    for (int axis = 0; axis < 3; ++axis) {
        const double counts = std::clamp(std::round(mps2[axis] * counts_per_mps2),
                                         -static_cast<double>(accel_counts_full_scale),
                                         static_cast<double>(accel_counts_full_scale - 1));
        out[axis] = counts / counts_per_mps2;
    }
    return out;
}

}  // namespace diddy::simulator
