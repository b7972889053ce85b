#pragma once
// A program a benchmark starts as a child process (a diddy-host, a batch run), its output in
// files, and how it ends: on its own, or made to.

#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace diddy::bench {

class ChildProcessError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Starts `arguments` (the first is the executable) with stderr in `log`, and stdout there too
// or, when `output` is given, in `output` (a batch run's --json report apart from its log).
// Throws ChildProcessError when it cannot start.
pid_t spawn_logged(const std::vector<std::string>& arguments, const std::filesystem::path& log,
                   const std::filesystem::path& output = {});

// SIGTERM, then waits for the process to exit; SIGKILL after `timeout`. Returns its wait
// status, or -1 when it had to be killed.
int end_process(pid_t pid, std::chrono::milliseconds timeout);

// Waits for the process to exit by itself and returns its wait status; after `timeout` ends
// it as end_process does and returns -1.
int wait_for_exit(pid_t pid, std::chrono::milliseconds timeout);

}  // namespace diddy::bench
