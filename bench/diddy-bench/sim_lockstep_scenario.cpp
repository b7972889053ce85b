#include "sim_lockstep_scenario.hpp"

#include "host_control.hpp"
#include "host_process.hpp"
#include "route_watch.hpp"

#include <cmath>

namespace diddy::bench {

namespace {

constexpr auto kArrivalTimeout = std::chrono::seconds(120);  // as scripts/run-prototype.sh's

}  // namespace

LockstepRun measure_lockstep_run(const BenchPaths& paths, const BenchOptions& options, int port,
                                 const LoopVariant& variant, const std::string& folder, int run) {
    const Workspace workspace(paths, folder + "/run" + std::to_string(run));
    const std::string url = lcm_url_for_port(port);
    const auto report = workspace.file("latency.json");
    auto [source, writer] = prepare_loop_source(paths, workspace, url, variant.whiteboard, options.estimator);
    const auto config = workspace.write_config(sim_loop_config(0.0, report, source, variant));
    const auto log = workspace.file("bench_lockstep.log");
    HostProcess host(sim_loop_launch(paths, "bench_lockstep", url, config, log));

    LockstepRun result;
    {
        HostControl control(url);
        control.wait_until_active(host.name(), kLoopComponents);
        RouteWatch watch(control.bus(), kDestinationX, kDestinationY);
        watch.send_goto();
        watch.wait_until_arrived(kArrivalTimeout);
        const auto seen = watch.snapshot();
        result.wall_s = std::chrono::duration<double>(seen.arrived_at - seen.sent_at).count();
        result.sim_s = static_cast<double>(seen.arrival->utime - seen.first->utime) / 1e6;
        result.estimate_distance_m = std::hypot(seen.arrival->x - kDestinationX, seen.arrival->y - kDestinationY);
        if (seen.truth_at_arrival) {
            result.truth_distance_m =
                std::hypot(seen.truth_at_arrival->x - kDestinationX, seen.truth_at_arrival->y - kDestinationY);
        }
    }
    host.terminate();  // the simulator writes its report in on_stop
    if (writer) result.writer = writer->stop();
    check_thread_mode(log, variant.shared_thread);
    result.loop = read_loop_latency_report(report);
    return result;
}

}  // namespace diddy::bench
