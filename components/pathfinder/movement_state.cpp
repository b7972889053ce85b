#include "movement_state.hpp"

namespace diddy::pathfinder {

const char* movement_state_name(MovementState state) {
    switch (state) {
        case MovementState::stopped: return "STOPPED";
        case MovementState::forward: return "FORWARD";
        case MovementState::breaking: return "BREAKING";
        case MovementState::rotate_left: return "ROTATE_LEFT";
        case MovementState::rotate_right: return "ROTATE_RIGHT";
        case MovementState::reverse: return "REVERSE";
    }
    return "UNKNOWN";
}

}  // namespace diddy::pathfinder
