#pragma once
// Reads the simulator's fault schedule, the array of tables `fault` in its config table
// ([[simulator.fault]]: the fault schedule of [simulator] in docs/configuration.md).
//
// Every entry is checked: a mistake throws diddy::ConfigError naming the entry
// ("[simulator] fault #2 (at_s = 20)"), the key, the value and what is allowed; an unknown key
// also its file and line. Marks `fault` as asked for, so the host does not refuse the table for it.

#include "fault_schedule.hpp"

#include <diddy/config.hpp>

#include <string>
#include <vector>

namespace diddy::simulator {

// In the file's order; `magnetometers` are the names a fault's sensor may take besides
// accelerometer_name and battery_name.
std::vector<Fault> faults_from_config(const diddy::Config& config, const std::vector<std::string>& magnetometers);

}  // namespace diddy::simulator
