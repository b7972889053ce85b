#pragma once
// The engine power of each movement state (thesis Figure 8.51), in percent per side:
//   FORWARD (100, 100), BREAKING (0, 0), ROTATE_LEFT (-100, 100), ROTATE_RIGHT (100, -100),
//   STOPPED (0, 0); and REVERSE (-100, -100), diddy's own (the safety layer's back-off).
//   The robot component scales it; the pathfinder expects it until the robot's
//   DIDDY_ENGINE_POWER says what it published.

#include <diddy/physical_state_t.hpp>

#include <cstdint>
#include <optional>
#include <utility>

namespace diddy {

// Left and right percent; none for a movement state that is none of the six.
inline std::optional<std::pair<int, int>> movement_power(int8_t movement_state) {
    switch (movement_state) {
        case physical_state_t::FORWARD: return std::pair{100, 100};
        case physical_state_t::ROTATE_LEFT: return std::pair{-100, 100};
        case physical_state_t::ROTATE_RIGHT: return std::pair{100, -100};
        case physical_state_t::REVERSE: return std::pair{-100, -100};
        case physical_state_t::BREAKING:
        case physical_state_t::STOPPED: return std::pair{0, 0};
        default: return std::nullopt;
    }
}

}  // namespace diddy
