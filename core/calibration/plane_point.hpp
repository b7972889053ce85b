#pragma once
// One sample of the horizontal field (body frame: x forward, y left), in micro-tesla: what
// the fits take. The vertical component plays no part: a turn on the flat cannot tell its
// offset, and the bearing does not use it.

namespace diddy::calibration {

struct PlanePoint {
    double x = 0.0;
    double y = 0.0;
};

}  // namespace diddy::calibration
