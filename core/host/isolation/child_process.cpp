#include "child_process.hpp"

#include <cerrno>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <stdexcept>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace diddy::host::isolation {

std::string describe_exit(int wait_status) {
    if (WIFSIGNALED(wait_status)) {
        const int signal = WTERMSIG(wait_status);
        const char* abbreviation = sigabbrev_np(signal);
        return "was killed by signal " + std::to_string(signal) + " (" +
               (abbreviation != nullptr ? "SIG" + std::string(abbreviation) + ": " : std::string()) +
               strsignal(signal) + ")";
    }
    if (WIFEXITED(wait_status)) {
        const int code = WEXITSTATUS(wait_status);
        if (code == 127) return "exited with code 127 (its program could not be run)";
        return "exited with code " + std::to_string(code);
    }
    return "ended (wait status " + std::to_string(wait_status) + ")";
}

ChildProcess::ChildProcess(const SpawnSettings& settings) {
    int pair[2];
    if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, pair) != 0) {
        throw std::runtime_error(std::string("cannot make a socket pair for a child host: ") + std::strerror(errno));
    }
    // Everything the child needs is made before fork: after it, in a process with threads,
    // only async-signal-safe calls may run until exec.
    std::vector<std::string> words;
    words.push_back(settings.program.string());
    words.insert(words.end(), settings.arguments.begin(), settings.arguments.end());
    std::vector<char*> argv;
    for (auto& word : words) argv.push_back(word.data());
    argv.push_back(nullptr);
    const pid_t parent = ::getpid();
    sigset_t none;
    sigemptyset(&none);
    rlimit files{};
    ::getrlimit(RLIMIT_NOFILE, &files);
    const int max_fd = files.rlim_cur == RLIM_INFINITY || files.rlim_cur > 65536 ? 65536 : static_cast<int>(files.rlim_cur);

    const pid_t pid = ::fork();
    if (pid < 0) {
        const int error = errno;
        ::close(pair[0]);
        ::close(pair[1]);
        throw std::runtime_error(std::string("cannot fork a child host: ") + std::strerror(error));
    }
    if (pid == 0) {
        ::prctl(PR_SET_PDEATHSIG, SIGKILL);
        if (::getppid() != parent) ::_exit(126);  // the host died before prctl took effect
        ::setpgid(0, 0);
        ::sigprocmask(SIG_SETMASK, &none, nullptr);  // the host blocks SIGTERM and SIGINT for its own wait
        if (settings.memory_limit_bytes > 0) {
            const rlimit limit{settings.memory_limit_bytes, settings.memory_limit_bytes};
            ::setrlimit(RLIMIT_AS, &limit);
        }
        if (pair[1] == kChildSocketFd) {
            ::fcntl(kChildSocketFd, F_SETFD, 0);
        } else {
            ::dup2(pair[1], kChildSocketFd);  // the copy is not close-on-exec
        }
        // Nothing else of the host: its LCM sockets, its files. (close_range needs Linux 5.9.)
        if (::close_range(kChildSocketFd + 1, ~0u, 0) != 0) {
            for (int fd = kChildSocketFd + 1; fd < max_fd; ++fd) ::close(fd);
        }
        ::execv(argv[0], argv.data());
        ::_exit(127);
    }
    ::close(pair[1]);
    pid_ = pid;
    socket_ = pair[0];
}

ChildProcess::~ChildProcess() {
    kill_now();
    wait_for_exit(std::chrono::milliseconds(-1));
    if (socket_ >= 0) ::close(socket_);
}

void ChildProcess::kill_now() {
    std::lock_guard lock(mutex_);
    if (!exit_) ::kill(pid_, SIGKILL);
}

std::optional<std::string> ChildProcess::wait_for_exit(std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    for (;;) {
        {
            // Never blocks with the lock held: a kill_now() from another thread waits at most
            // for one waitpid(WNOHANG).
            std::lock_guard lock(mutex_);
            if (exit_) return exit_;
            int status = 0;
            const pid_t done = ::waitpid(pid_, &status, WNOHANG);
            if (done == pid_) {
                exit_ = describe_exit(status);
                return exit_;
            }
            if (done < 0 && errno != EINTR) {
                exit_ = std::string("gone (waitpid: ") + std::strerror(errno) + ")";
                return exit_;
            }
        }
        if (timeout.count() >= 0 && std::chrono::steady_clock::now() >= deadline) return std::nullopt;
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
}

}  // namespace diddy::host::isolation
