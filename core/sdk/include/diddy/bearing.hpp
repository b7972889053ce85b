#pragma once
// Compass bearings (bus contract): degrees, 0 = north (+y), 90 = east (+x), clockwise positive.
// Every wrap of a bearing or a turn in diddy is one of these, in degrees or (the pathfinder's
// estimator) radians.

#include <cmath>
#include <numbers>

namespace diddy {

// Degrees to radians and back, for the trigonometry of bearings and turns.
constexpr double radians(double angle_deg) { return angle_deg * std::numbers::pi / 180.0; }
constexpr double degrees(double angle_rad) { return angle_rad * 180.0 / std::numbers::pi; }

// The same angle in [0, full_turn): 360 for degrees, 2 pi for radians.
inline double wrap_angle(double angle, double full_turn) {
    double wrapped = std::fmod(angle, full_turn);
    if (wrapped < 0.0) {
        wrapped += full_turn;
    }
    // -1e-17 + 360 rounds to 360, which is north again.
    if (wrapped >= full_turn) {
        wrapped = 0.0;
    }
    return wrapped;
}

// The same turn in (-full_turn / 2, full_turn / 2]: a half turn is +half, whichever its sign.
inline double wrap_turn(double turn, double full_turn) {
    const double wrapped = wrap_angle(turn, full_turn);
    return wrapped > full_turn / 2.0 ? wrapped - full_turn : wrapped;
}

// The same direction in [0, 360).
inline double wrap_bearing_deg(double bearing_deg) { return wrap_angle(bearing_deg, 360.0); }

// The same turn in (-180, 180]: negative turns left (counter-clockwise), positive turns right.
// Exactly 180 either way is +180 (std::remainder would give -180 for -180 and for 540).
inline double wrap_turn_deg(double turn_deg) { return wrap_turn(turn_deg, 360.0); }

// The same bearing and turn in radians: [0, 2 pi) and (-pi, pi].
inline double wrap_bearing_rad(double bearing_rad) { return wrap_angle(bearing_rad, 2.0 * std::numbers::pi); }
inline double wrap_turn_rad(double turn_rad) { return wrap_turn(turn_rad, 2.0 * std::numbers::pi); }

// The turn from one bearing to the next the short way round, in (-180, 180]: 350 to 10 is +20.
inline double turn_between_deg(double from_deg, double to_deg) { return wrap_turn_deg(to_deg - from_deg); }

// How much a way from a through b to c turns at b, either way, in [0, 180]: 0 straight on, 90 a
// right angle (points in the world frame: x east, y north). A lane's corners, which traffic and
// a pathfinder under traffic judge alike.
inline double turn_at_deg(double a_x, double a_y, double b_x, double b_y, double c_x, double c_y) {
    const double in_deg = std::atan2(b_x - a_x, b_y - a_y) * 180.0 / std::numbers::pi;
    const double out_deg = std::atan2(c_x - b_x, c_y - b_y) * 180.0 / std::numbers::pi;
    return std::abs(turn_between_deg(in_deg, out_deg));
}

// How far a sequence of bearings (or of any angles in degrees) has turned, each step taken the
// short way round (turn_between_deg): 350, 10, 30 has turned +40, and ten full turns read 3600,
// not 0. It holds so long as the robot turns less than half a turn between two bearings.
class TurnedAngle {
public:
    // The next bearing. Returns it unwrapped: the first as given, each next one the previous
    // unwrapped plus the step (350, 10, 30 unwrap to 350, 370, 390).
    double add(double bearing_deg) {
        if (!started_) {
            started_ = true;
            first_ = bearing_deg;
        } else {
            turned_ += turn_between_deg(last_, bearing_deg);
        }
        last_ = bearing_deg;
        return first_ + turned_;
    }
    // From the first bearing to the latest, signed: positive turned right (clockwise); 0 until
    // the second.
    double turned_deg() const { return turned_; }

private:
    bool started_ = false;
    double first_ = 0.0;
    double last_ = 0.0;
    double turned_ = 0.0;
};

}  // namespace diddy
