#pragma once
// The true pose of the simulated robot, in the bus contract's units and frames: world x east,
// y north (metres), compass bearing [0, 360) with 0 north, 90 east, clockwise positive.

namespace diddy::simulator {

struct Pose {
    double x_m = 0.0;
    double y_m = 0.0;
    double bearing_deg = 0.0;
    double velocity_mps = 0.0;           // along the body x axis (forward)
    double angular_velocity_dps = 0.0;   // rate of change of the bearing over the last step, clockwise positive
    double acceleration_mps2 = 0.0;      // mean forward acceleration over the last step
};

}  // namespace diddy::simulator
