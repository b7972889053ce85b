#include "footprint_scenario.hpp"

#include "host_control.hpp"
#include "host_process.hpp"

#include <chrono>
#include <thread>

namespace diddy::bench {

std::vector<HostFootprint> measure_footprint(const BenchPaths& paths, const BenchOptions& options, int port) {
    const Workspace workspace(paths, "footprint");
    const std::string url = lcm_url_for_port(port);
    std::vector<std::string> loads, names;
    for (int i = 1; i <= kIdleComponents; ++i) {
        names.push_back("idle" + std::to_string(i));
        loads.push_back(names.back() + "=" + paths.component("command_log").string());
    }
    HostProcess idle(HostLaunch{paths.diddy_host(), "bench_idle", url, "", loads, workspace.file("bench_idle.log")});
    HostProcess empty(HostLaunch{paths.diddy_host(), "bench_empty", url, "", {}, workspace.file("bench_empty.log")});
    {
        HostControl control(url);
        control.wait_until_active(idle.name(), names);
        control.wait_until_active(empty.name(), {});
    }  // nobody but the two hosts on the bus from here
    std::this_thread::sleep_for(std::chrono::seconds(2));  // start-up work done

    const auto began = std::chrono::steady_clock::now();
    const CpuTime idle_before = cpu_time(idle.pid()), empty_before = cpu_time(empty.pid());
    std::this_thread::sleep_for(std::chrono::duration<double>(options.idle_seconds));
    const CpuTime idle_after = cpu_time(idle.pid()), empty_after = cpu_time(empty.pid());
    const double window = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();

    auto footprint = [&](std::string description, int components, pid_t pid, CpuTime before, CpuTime after) {
        return HostFootprint{std::move(description), components, memory_usage(pid),
                             100.0 * (after.stat_seconds - before.stat_seconds) / window,
                             100.0 * (after.clock_seconds - before.clock_seconds) / window};
    };
    return {
        footprint("diddy-host, 8 idle components (command_log.so as idle1..idle8)", kIdleComponents, idle.pid(),
                  idle_before, idle_after),
        footprint("diddy-host, no component (for comparison)", 0, empty.pid(), empty_before, empty_after),
    };
}

}  // namespace diddy::bench
