#pragma once
// What an estimator says about the robot: where it is, where it faces, how fast it goes and,
// from the fused estimator, how sure it is of that.

#include <optional>

namespace diddy::pathfinder {

// One standard deviation, or the position's covariance: what DIDDY_PHYSICAL_STATE carries.
struct Uncertainty {
    double xx_m2 = 0.0;          // position covariance, world frame
    double xy_m2 = 0.0;
    double yy_m2 = 0.0;
    double bearing_sd_deg = 0.0;
    double velocity_sd_mps = 0.0;
};

// Where every estimator starts.
struct StartPose {
    double x = 1.0;
    double y = 1.0;
    double bearing_deg = 90.0;  // until the first bearing arrives
};

struct Estimate {
    double x = 0.0;                   // m, world frame, east
    double y = 0.0;                   // m, world frame, north
    double bearing_deg = 0.0;         // compass, [0, 360)
    double velocity_mps = 0.0;        // along body x, negative only while backing off (REVERSE)
    double acceleration_mps2 = 0.0;   // along body x, signed (negative while braking)
    std::optional<Uncertainty> uncertainty;  // none from dead reckoning
};

}  // namespace diddy::pathfinder
