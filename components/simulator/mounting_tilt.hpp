#pragma once
// The XLoBorg is never mounted perfectly level: a hand-assembled chassis leaves the board
// tilted by a degree or so. The robot drives on a level floor, so the sensors see the level
// frame (x forward, y left, z up, turned with the bearing) through a fixed tilt:
//
//   pitch > 0  nose up:          a static accelerometer reads x = +g sin(pitch)
//   roll > 0   left side up:     y = +g cos(pitch) sin(roll)
//
// The tilt is pitch about the level left axis, then roll about the tilted forward axis. A
// static accelerometer reads +g along the body's up (it measures the specific force).

#include <Eigen/Core>

namespace diddy::simulator {

struct Tilt {
    double roll_deg = 0.0;
    double pitch_deg = 0.0;

    bool level() const { return roll_deg == 0.0 && pitch_deg == 0.0; }
};

// Takes a vector in the level frame to the tilted body frame.
Eigen::Matrix3d level_to_body(const Tilt& tilt);

}  // namespace diddy::simulator
