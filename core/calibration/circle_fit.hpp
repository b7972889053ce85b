#pragma once
// The circle the horizontal field draws while the robot turns on the flat: its centre is the
// hard-iron offset (x, y), its radius the strength of the horizontal field.

#include "plane_point.hpp"

#include <optional>
#include <span>

namespace diddy::calibration {

struct CircleFit {
    double centre_x = 0.0;  // uT
    double centre_y = 0.0;  // uT
    double radius = 0.0;    // uT
    double rms = 0.0;       // uT: the root mean square of the samples' distances from the circle
};

// The least-squares circle through the points: an algebraic fit (Kasa's, linear, no start
// needed) refined to the geometric one (least squares of the distances to the circle), which
// stays unbiased when the points cover only an arc. nullopt for fewer than 3 points, or
// points on a line (no circle fits them).
std::optional<CircleFit> fit_circle(std::span<const PlanePoint> points);

}  // namespace diddy::calibration
