#pragma once
// Which hosts run which component instances, for commands that act on a component by what it
// is (the robot, the magnetometer) rather than by its name.

#include "host_client.hpp"

#include <diddy/component_status_t.hpp>

#include <string>
#include <vector>

namespace diddy::ctl {

struct FoundInstance {
    std::string host;
    component_status_t status;
};

// The instance named `name` when it is not "", else every instance loaded from a library
// whose file name is `library` ("robot.so"), on every host of the directory.
std::vector<FoundInstance> find_instances(const host_client::BusDirectory& directory, const std::string& library,
                                          const std::string& name);

// "robot on host sim, robot on host pi"
std::string instance_list(const std::vector<FoundInstance>& instances);
// "sim, pi"
std::string host_list(const host_client::BusDirectory& directory);

}  // namespace diddy::ctl
