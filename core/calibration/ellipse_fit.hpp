#pragma once
// The ellipse the horizontal field draws when iron near the sensor also bends the field
// (soft iron): a different gain along x than along y. Its centre is the hard-iron offset;
// a scale per axis turns it back into a circle.
//
// Only ellipses whose axes lie along the body's x and y: soft iron from the DiddyBorg's
// motors and chassis is mostly that, and a tilted ellipse would need a 2x2 matrix where the
// magnetometer applies a scale per axis.

#include "plane_point.hpp"

#include <optional>
#include <span>

namespace diddy::calibration {

struct EllipseFit {
    double centre_x = 0.0;     // uT
    double centre_y = 0.0;     // uT
    double semi_axis_x = 0.0;  // uT
    double semi_axis_y = 0.0;  // uT
    // The radius of the corrected circle: sqrt(semi_axis_x * semi_axis_y), the circle of the
    // same area, so the corrected field keeps about the strength it had.
    double radius = 0.0;
    double scale_x = 1.0;      // radius / semi_axis_x: what the magnetometer multiplies x by
    double scale_y = 1.0;
    double rms = 0.0;          // uT: of |corrected point| - radius
};

// The least-squares axis-aligned ellipse through the points: an algebraic fit refined to the
// least squares of each point's corrected distance from the circle. nullopt for fewer than 5
// points, or points no ellipse of this kind fits (too short an arc, a line).
std::optional<EllipseFit> fit_axis_aligned_ellipse(std::span<const PlanePoint> points);

// The point with the ellipse's offset taken off and its scale applied: on the circle of
// `radius` when the fit is exact.
PlanePoint corrected(const EllipseFit& ellipse, PlanePoint point);

}  // namespace diddy::calibration
