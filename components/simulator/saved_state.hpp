#pragma once
// What the simulator hands across a reload, as JSON: the true pose, the power it drives with,
// the step count and sim time, the random generators, each sensor's last reading (which a
// stuck sensor repeats) and what the motors and the chargers did to the battery, so a reloaded
// simulator carries on where the old one stopped. In a world of named robots, each robot's
// under its name too.

#include "obstacles.hpp"
#include "simulated_robot.hpp"

#include <optional>
#include <vector>

#include <cstdint>
#include <string>

namespace diddy::simulator {

// One robot of a world of named robots ([[simulator.robots]]).
struct NamedRobotState {
    std::string name;
    RobotState robot;
};

struct SavedState {
    RobotState robot;       // the first robot's (the only one, without [[simulator.robots]])
    int64_t sim_utime = 0;  // the sim time of the last published step
    std::optional<std::vector<map::Box>> obstacles;  // the world's, with a map (none saved without one)
    std::vector<NamedRobotState> robots;  // every robot's, by name, in a world of named robots
};

std::string to_json(const SavedState& state);
// Throws std::invalid_argument saying what is missing or wrong.
SavedState saved_state_from_json(const std::string& text);

}  // namespace diddy::simulator
