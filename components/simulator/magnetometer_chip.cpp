#include "magnetometer_chip.hpp"

#include <algorithm>
#include <cmath>

namespace diddy::simulator {

Eigen::Vector3d quantise_field_ut(const Eigen::Vector3d& field_ut, double resolution_ut, double range_ut) {
    Eigen::Vector3d out = field_ut;
    for (int axis = 0; axis < 3; ++axis) {
        if (range_ut > 0.0) {
            out[axis] = std::clamp(out[axis], -range_ut, range_ut);
        }
        if (resolution_ut > 0.0) {
            out[axis] = std::round(out[axis] / resolution_ut) * resolution_ut;
        }
    }
    return out;
}

}  // namespace diddy::simulator
