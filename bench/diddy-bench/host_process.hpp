#pragma once
// One diddy-host that the benchmark starts as a child process, its output in a log file.
// The destructor ends it, so no host outlives a scenario, even one that threw.

#include "child_process.hpp"

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

namespace diddy::bench {

struct HostLaunch {
    std::filesystem::path executable;  // build/bin/diddy-host
    std::string name;
    std::string lcm_url;               // "" = none (a batch run joins no bus)
    std::filesystem::path config;      // "" = none
    std::vector<std::string> loads;    // NAME=PATH
    std::filesystem::path log;
};

// The command line of `launch`: the executable first, then --name, --lcm-url, the component
// directories, --config and the --loads.
std::vector<std::string> host_arguments(const HostLaunch& launch);

class HostProcess {
public:
    explicit HostProcess(const HostLaunch& launch);  // throws BenchError when it cannot start
    ~HostProcess();
    HostProcess(const HostProcess&) = delete;
    HostProcess& operator=(const HostProcess&) = delete;

    pid_t pid() const { return pid_; }
    const std::string& name() const { return name_; }

    // SIGTERM, which makes the host stop its components (their on_stop writes the reports),
    // then waits for it to exit; SIGKILL after `timeout`. Returns false when it had to kill.
    bool terminate(std::chrono::milliseconds timeout = std::chrono::milliseconds(10000));

private:
    std::string name_;
    pid_t pid_ = -1;
};

}  // namespace diddy::bench
