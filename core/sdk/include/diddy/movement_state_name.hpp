#pragma once
// The names of the movement states on DIDDY_PHYSICAL_STATE, as tools print them (diddy-trace's
// CSV, the control panel's page): STOPPED, FORWARD, BREAKING, ROTATE_LEFT, ROTATE_RIGHT, REVERSE.

#include <diddy/physical_state_t.hpp>

#include <cstdint>

namespace diddy {

inline const char* movement_state_name(int8_t movement_state) {
    switch (movement_state) {
        case physical_state_t::STOPPED: return "STOPPED";
        case physical_state_t::FORWARD: return "FORWARD";
        case physical_state_t::BREAKING: return "BREAKING";
        case physical_state_t::ROTATE_LEFT: return "ROTATE_LEFT";
        case physical_state_t::ROTATE_RIGHT: return "ROTATE_RIGHT";
        case physical_state_t::REVERSE: return "REVERSE";
    }
    return "UNKNOWN";
}

}  // namespace diddy
