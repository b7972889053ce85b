#pragma once
// Worlds made in code for the range model's tests (tests/support/test_world.hpp), and a robot
// facing east on one.

#include "pose.hpp"
#include "test_world.hpp"

namespace diddy::simulator::test {

using diddy::test::TestWorld;

// The robot at (x, y) facing east: body forward is +x, left is +y.
inline Pose facing_east(double x, double y) {
    Pose pose;
    pose.x_m = x;
    pose.y_m = y;
    pose.bearing_deg = 90.0;
    return pose;
}

}  // namespace diddy::simulator::test
