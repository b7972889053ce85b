#include "host_process.hpp"

#include "bench_setup.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cstring>
#include <thread>

extern char** environ;

namespace diddy::bench {

HostProcess::HostProcess(const HostLaunch& launch) : name_(launch.name) {
    std::vector<std::string> arguments = {launch.executable.string(), "--name", launch.name, "--lcm-url",
                                          launch.lcm_url};
    if (!launch.config.empty()) {
        arguments.insert(arguments.end(), {"--config", launch.config.string()});
    }
    for (const auto& load : launch.loads) {
        arguments.insert(arguments.end(), {"--load", load});
    }
    std::vector<char*> argv;
    for (auto& argument : arguments) argv.push_back(argument.data());
    argv.push_back(nullptr);

    posix_spawn_file_actions_t files;
    posix_spawn_file_actions_init(&files);
    posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, launch.log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&files, STDOUT_FILENO, STDERR_FILENO);
    const int error = posix_spawn(&pid_, argv[0], &files, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&files);
    if (error != 0) {
        throw BenchError("cannot start " + launch.executable.string() + ": " + std::strerror(error) +
                         "; build it first (bench/run.sh does)");
    }
}

HostProcess::~HostProcess() { terminate(); }

bool HostProcess::terminate(std::chrono::milliseconds timeout) {
    if (pid_ <= 0) {
        return true;
    }
    kill(pid_, SIGTERM);
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    bool clean = true;
    while (waitpid(pid_, nullptr, WNOHANG) == 0) {
        if (std::chrono::steady_clock::now() > deadline) {
            kill(pid_, SIGKILL);
            waitpid(pid_, nullptr, 0);
            clean = false;
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    pid_ = -1;
    return clean;
}

}  // namespace diddy::bench
