#pragma once
// The name a program goes by on the bus when it is given none: this machine's and the
// process's, "hostname-pid", unique among the programs on one bus and telling where to look.

#include <unistd.h>

#include <string>

namespace diddy::runtime {

inline std::string default_bus_name() {
    char hostname[256] = {};
    gethostname(hostname, sizeof hostname - 1);
    return std::string(hostname) + "-" + std::to_string(getpid());
}

}  // namespace diddy::runtime
