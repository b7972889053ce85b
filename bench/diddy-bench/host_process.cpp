#include "host_process.hpp"

#include "bench_setup.hpp"

namespace diddy::bench {

std::vector<std::string> host_arguments(const HostLaunch& launch) {
    // The build's components and the benchmark's own (build-bench/bench/components/): a host
    // loads only from the directories it is given.
    const std::filesystem::path build = launch.executable.parent_path().parent_path();
    std::vector<std::string> arguments = {launch.executable.string(), "--name", launch.name};
    if (!launch.lcm_url.empty()) {
        arguments.insert(arguments.end(), {"--lcm-url", launch.lcm_url});
    }
    arguments.insert(arguments.end(), {"--component-dir", (build / "components").string(), "--component-dir",
                                       (build / "bench" / "components").string()});
    if (!launch.config.empty()) {
        arguments.insert(arguments.end(), {"--config", launch.config.string()});
    }
    for (const auto& load : launch.loads) {
        arguments.insert(arguments.end(), {"--load", load});
    }
    return arguments;
}

HostProcess::HostProcess(const HostLaunch& launch) : name_(launch.name) {
    pid_ = spawn_logged(host_arguments(launch), launch.log);
}

HostProcess::~HostProcess() { terminate(); }

bool HostProcess::terminate(std::chrono::milliseconds timeout) {
    if (pid_ <= 0) {
        return true;
    }
    const bool clean = end_process(pid_, timeout) != -1;
    pid_ = -1;
    return clean;
}

}  // namespace diddy::bench
