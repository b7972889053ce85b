#pragma once
// The component libraries the page offers to install: the .so files in the given directories
// and in their subdirectories one level down (build/components/hw/ beside build/components/),
// less those that cannot run in the bus's setting: in a simulation (a host on simulated time,
// or one with the simulator loaded) the hardware drivers (a hw/ directory) and the fake world
// (fakes/), which drive a robot of their own, real or fake, where the simulator plays it; a
// driver there finds no I2C device and fails.

#include <set>
#include <string>

namespace diddy::panel {

// Absolute paths, sorted; directories that do not exist or cannot be read are skipped.
std::set<std::string> component_libraries(const std::set<std::string>& directories);

// A driver or fake: its .so lies in a directory named hw or fakes.
bool drives_a_robot(const std::string& path);

struct InstallList {
    std::set<std::string> libraries;  // what the page offers, and the only paths an install may name
    std::string left_out;             // what was left out and why, for the page; "" when nothing was
};

// `simulation`: why the bus is a simulation ("host sim runs on simulated time"), "" when it is not.
InstallList install_list(const std::set<std::string>& libraries, const std::string& simulation);

}  // namespace diddy::panel
