#pragma once
// How long the motors drive on without a new DIDDY_ENGINE_POWER. The DiddyBorg's motor boards
// (ThunderBorg, PicoBorg Reverse) have it built in: their comms failsafe turns the motors off
// 250 ms after the last motor command. The motor drivers' deadman (deadman_ms) and the
// simulator's (its deadman_ms, in sim time) default to it, so that a controller that stops
// publishing stops the robot in simulation as it does on the robot. Whoever publishes
// DIDDY_ENGINE_POWER while the robot is to move sends one well within it.

#include <cstdint>

namespace diddy {

inline constexpr int64_t motor_deadman_ms = 250;

}  // namespace diddy
