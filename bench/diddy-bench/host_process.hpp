#pragma once
// One diddy-host that the benchmark starts as a child process, its output in a log file.
// The destructor ends it, so no host outlives a scenario, even one that threw.

#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

namespace diddy::bench {

// Starts `arguments` (the first is the executable) with stdout and stderr in `log`.
// Throws BenchError when it cannot start.
pid_t spawn_logged(const std::vector<std::string>& arguments, const std::filesystem::path& log);

// SIGTERM, then waits for the process to exit; SIGKILL after `timeout`. Returns its wait
// status, or -1 when it had to be killed.
int end_process(pid_t pid, std::chrono::milliseconds timeout);

struct HostLaunch {
    std::filesystem::path executable;  // build/bin/diddy-host
    std::string name;
    std::string lcm_url;
    std::filesystem::path config;      // "" = none
    std::vector<std::string> loads;    // NAME=PATH
    std::filesystem::path log;
};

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
