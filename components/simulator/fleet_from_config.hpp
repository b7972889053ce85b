#pragma once
// The robots of one simulated world: [[simulator.robots]] tables, each a name, a start pose and
// optionally its battery at the start (docs/configuration.md, "[simulator]"). Without any, the
// world holds one robot with no name at start_x, start_y, start_bearing_deg, as before.

#include "simulator_settings.hpp"

#include <diddy/config.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace diddy::simulator {

// Reads the tables into settings.robots, after the map (it checks each start on it and that no
// two robots start overlapping). Throws diddy::ConfigError naming the entry, the key and the fix.
void fleet_from_config(const diddy::Config& config, SimulatorSettings& settings);

// The settings one robot of the world is simulated with: its start, its battery when it has its
// own, and for a named robot its own seed (mixed from the world's seed and its name), so adding
// a robot changes no other's run.
SimulatorSettings robot_settings(const SimulatorSettings& world, const RobotStart& robot);

}  // namespace diddy::simulator
