#pragma once
// What the pathfinder tells the robot to do next (the thesis's MovementState). The values
// are those of physical_state_t's constants; pathfinder_component.cpp checks that they match.

#include <cstdint>

namespace diddy::pathfinder {

enum class MovementState : int8_t {
    stopped = 0,
    forward = 1,
    breaking = 2,  // the thesis's (and the bus contract's) spelling
    rotate_left = 3,   // counter-clockwise: the compass bearing decreases
    rotate_right = 4,  // clockwise: the compass bearing increases
    reverse = 5,       // straight back: not the thesis's; only the safety layer's back-off (back_off.hpp)
};

const char* movement_state_name(MovementState state);

}  // namespace diddy::pathfinder
