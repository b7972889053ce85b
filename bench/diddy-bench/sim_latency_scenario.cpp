#include "sim_latency_scenario.hpp"

#include "host_control.hpp"
#include "host_process.hpp"
#include "route_watch.hpp"

#include <memory>
#include <thread>

namespace diddy::bench {

LoopLatencyMeasurement measure_loop_latency(const BenchPaths& paths, const BenchOptions& options, int port,
                                            const std::string& folder, const LoopVariant& variant) {
    const Workspace workspace(paths, folder);
    const std::string url = lcm_url_for_port(port);
    const auto report = workspace.file("latency.json");
    auto [source, writer] = prepare_loop_source(paths, workspace, url, variant.whiteboard, options.estimator);
    const auto config = workspace.write_config(sim_loop_config(1.0, report, source, variant));
    const auto log = workspace.file("bench_latency.log");
    HostProcess host(sim_loop_launch(paths, "bench_latency", url, config, log));

    LoopLatencyMeasurement measurement;
    {
        HostControl control(url);
        control.wait_until_active(host.name(), kLoopComponents);
        RouteWatch watch(control.bus(), kDestinationX, kDestinationY);
        watch.send_goto();
        watch.wait_until_taken(std::chrono::seconds(3));
    }  // control's socket leaves the group: only the host hears the loop
    const auto began = std::chrono::steady_clock::now();
    std::this_thread::sleep_for(std::chrono::duration<double>(options.latency_seconds));
    {
        HostControl control(url);  // a glance at the last state, a few ms at the end of the window
        RouteWatch watch(control.bus(), kDestinationX, kDestinationY);
        const auto glance_until = std::chrono::steady_clock::now() + std::chrono::seconds(1);
        while (!watch.snapshot().last && std::chrono::steady_clock::now() < glance_until) {
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
        const auto last = watch.snapshot().last;
        measurement.driving_at_end = last && last->has_destination;
    }
    measurement.window_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
    host.terminate();  // the simulator writes its report in on_stop
    if (writer) measurement.writer = writer->stop();
    check_thread_mode(log, variant.shared_thread);
    measurement.loop = read_loop_latency_report(report);
    return measurement;
}

}  // namespace diddy::bench
