#pragma once
// A child process of the host, joined to it by a socket pair, that cannot outlive it.
//
// Why PR_SET_PDEATHSIG and not (only) a pipe the child watches: the kernel sends the child
// SIGKILL the moment its parent dies, however it dies (SIGKILL of the host included), and
// whatever the child is doing: a component that hangs, spins or blocks every thread of the
// child still dies with the host. A watched pipe needs a child thread that is still able to
// read it. The socket pair is there too: the child's control loop exits when it closes, the
// orderly way out. PDEATHSIG follows the thread that forked, so the host spawns children
// from its control thread, which lives as long as the host.
//
// The child also gets a process group of its own (a Ctrl-C at the terminal goes to the
// host, which stops its children in order) and, when asked, a limit on its address space.

#include <chrono>
#include <cstddef>
#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <vector>
#include <sys/types.h>

namespace diddy::host::isolation {

// The child's end of the socket pair is this file descriptor.
inline constexpr int kChildSocketFd = 3;

struct SpawnSettings {
    std::filesystem::path program;
    std::vector<std::string> arguments;  // after argv[0]
    std::size_t memory_limit_bytes = 0;  // RLIMIT_AS; 0 = none
};

// What became of a child: "was killed by signal 11 (SIGSEGV: Segmentation fault)", "exited with code 3".
std::string describe_exit(int wait_status);

class ChildProcess {
public:
    // Forks and executes `settings.program`. Throws std::runtime_error naming the program
    // and the reason when it cannot (a missing program shows as the child's exit code 127).
    explicit ChildProcess(const SpawnSettings& settings);
    // Kills (SIGKILL) and reaps it if it still runs.
    ~ChildProcess();
    ChildProcess(const ChildProcess&) = delete;
    ChildProcess& operator=(const ChildProcess&) = delete;

    pid_t pid() const { return pid_; }
    int socket() const { return socket_; }  // the host's end

    // SIGKILL, unless it has been reaped (then the pid may be another process's already).
    void kill_now();
    // Waits up to `timeout` (negative: for ever) for it to end; how it ended, once it has.
    // Any thread may call these: reaping and killing never race.
    std::optional<std::string> wait_for_exit(std::chrono::milliseconds timeout);

private:
    pid_t pid_ = -1;
    int socket_ = -1;
    std::mutex mutex_;  // guards the reaping and exit_
    std::optional<std::string> exit_;
};

}  // namespace diddy::host::isolation
