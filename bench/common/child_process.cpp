#include "child_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <thread>

extern char** environ;

namespace diddy::bench {

pid_t spawn_logged(const std::vector<std::string>& arguments, const std::filesystem::path& log,
                   const std::filesystem::path& output) {
    std::vector<std::string> copy = arguments;
    std::vector<char*> argv;
    for (auto& argument : copy) argv.push_back(argument.data());
    argv.push_back(nullptr);

    posix_spawn_file_actions_t files;
    posix_spawn_file_actions_init(&files);
    posix_spawn_file_actions_addopen(&files, STDERR_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (output.empty()) {
        posix_spawn_file_actions_adddup2(&files, STDERR_FILENO, STDOUT_FILENO);
    } else {
        posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, output.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    }
    pid_t pid = -1;
    const int error = posix_spawn(&pid, argv[0], &files, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&files);
    if (error != 0) {
        throw ChildProcessError("cannot start " + arguments.front() + ": " + std::strerror(error) +
                         "; build it first (bench/run.sh does)");
    }
    return pid;
}

int end_process(pid_t pid, std::chrono::milliseconds timeout) {
    kill(pid, SIGTERM);
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    int status = 0;
    while (waitpid(pid, &status, WNOHANG) == 0) {
        if (std::chrono::steady_clock::now() > deadline) {
            kill(pid, SIGKILL);
            waitpid(pid, nullptr, 0);
            return -1;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return status;
}

int wait_for_exit(pid_t pid, std::chrono::milliseconds timeout) {
    // A pidfd is readable once the process has exited: its exit is seen at once, without the
    // steps of a polling loop (a batch run's whole process takes about a tenth of a second).
    // (The system call itself: glibc 2.36's <sys/pidfd.h> declares pidfd_open without C linkage.)
    const int pidfd = static_cast<int>(syscall(SYS_pidfd_open, pid, 0));
    if (pidfd < 0) {  // a kernel without pidfds: look every millisecond
        const auto deadline = std::chrono::steady_clock::now() + timeout;
        int status = 0;
        while (waitpid(pid, &status, WNOHANG) == 0) {
            if (std::chrono::steady_clock::now() > deadline) {
                end_process(pid, std::chrono::seconds(10));
                return -1;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
        return status;
    }
    pollfd exited{pidfd, POLLIN, 0};
    int ready = 0;
    do {
        ready = poll(&exited, 1, static_cast<int>(timeout.count()));
    } while (ready < 0 && errno == EINTR);
    close(pidfd);
    if (ready <= 0) {
        end_process(pid, std::chrono::seconds(10));
        return -1;
    }
    int status = 0;
    waitpid(pid, &status, 0);
    return status;
}

}  // namespace diddy::bench
