#pragma once
// The names of a robot's states in traffic_status_t, as tools print them (the control panel's
// page): idle, moving, held, failed, unknown (docs/traffic.md).

#include <diddy/traffic_robot_t.hpp>

#include <cstdint>

namespace diddy {

inline const char* traffic_state_name(int8_t state) {
    switch (state) {
        case traffic_robot_t::IDLE: return "idle";
        case traffic_robot_t::MOVING: return "moving";
        case traffic_robot_t::HELD: return "held";
        case traffic_robot_t::FAILED: return "failed";
    }
    return "unknown";
}

}  // namespace diddy
