#pragma once
// The child side of an isolated instance: a host of one component, driven over its socket
// by the host that started it (diddy-child-host runs this). It opens the library, says
// hello, then does what it is told: construct, start, stop, save, restore, exit. The
// component runs in a ComponentInstance on the same bus as everyone else, so its peers
// cannot tell it from one in-process. It never decides a state: the host does.

#include "component_instance.hpp"

#include <filesystem>
#include <string>

namespace diddy::host::isolation {

struct ChildHostOptions {
    int socket_fd = 3;
    std::filesystem::path library;            // the .so, already admitted by the host
    std::filesystem::path private_directory;  // where its private copy goes
    std::string lcm_url;
    bool sim_time = false;
    bool in_host_delivery = true;
    InstanceSettings instance;
};

// Runs until told to exit or until the host's end of the socket closes. Returns the exit code.
int run_child_host(const ChildHostOptions& options);

}  // namespace diddy::host::isolation
