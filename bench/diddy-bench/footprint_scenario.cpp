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
    const double idle_cpu_before = cpu_seconds(idle.pid());
    const double empty_cpu_before = cpu_seconds(empty.pid());
    std::this_thread::sleep_for(std::chrono::duration<double>(options.idle_seconds));
    const double idle_cpu = cpu_seconds(idle.pid()) - idle_cpu_before;
    const double empty_cpu = cpu_seconds(empty.pid()) - empty_cpu_before;
    const double window = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();

    return {
        {"diddy-host, 8 idle components (command_log.so as idle1..idle8)", kIdleComponents,
         memory_usage(idle.pid()), 100.0 * idle_cpu / window},
        {"diddy-host, no component (for comparison)", 0, memory_usage(empty.pid()), 100.0 * empty_cpu / window},
    };
}

}  // namespace diddy::bench
