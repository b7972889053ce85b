#include "mounting_tilt.hpp"

#include <cmath>
#include <numbers>

namespace diddy::simulator {

Eigen::Matrix3d level_to_body(const Tilt& tilt) {
    const double roll = tilt.roll_deg * std::numbers::pi / 180.0;
    const double pitch = tilt.pitch_deg * std::numbers::pi / 180.0;
    const double cr = std::cos(roll), sr = std::sin(roll);
    const double cp = std::cos(pitch), sp = std::sin(pitch);
    // The body's axes in the level frame: nose up by pitch (a right-handed turn of -pitch about
    // the left axis), then left side up by roll (a right-handed turn of roll about the new
    // forward axis). Their rows, the transpose, take level vectors into the body.
    Eigen::Matrix3d nose_up;
    nose_up << cp, 0.0, -sp,
        0.0, 1.0, 0.0,
        sp, 0.0, cp;
    Eigen::Matrix3d left_up;
    left_up << 1.0, 0.0, 0.0,
        0.0, cr, -sr,
        0.0, sr, cr;
    const Eigen::Matrix3d body_in_level = nose_up * left_up;
    return body_in_level.transpose();
}

}  // namespace diddy::simulator
