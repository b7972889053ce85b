#include "sim_batch_scenario.hpp"

#include "host_process.hpp"
#include "route_arrival_line.hpp"

#include <sys/wait.h>

namespace diddy::bench {

namespace {

constexpr double kWithinSeconds = 120;  // [batch] within_s, as scripts/run-prototype.sh --batch's
// Beyond the route's own limit: start-up and stopping; a host still running then is stuck.
constexpr auto kExitTimeout = std::chrono::seconds(static_cast<int>(kWithinSeconds) + 30);

std::string exit_text(int status) {
    if (status == -1) return "was still running after " + std::to_string(kExitTimeout.count()) + " s and was killed";
    if (WIFEXITED(status)) return "exited " + std::to_string(WEXITSTATUS(status));
    if (WIFSIGNALED(status)) return "was killed by signal " + std::to_string(WTERMSIG(status));
    return "ended with wait status " + std::to_string(status);
}

}  // namespace

BatchRun measure_batch_run(const BenchPaths& paths, const BenchOptions& options, bool shared_thread,
                           const std::string& folder, int run) {
    const Workspace workspace(paths, folder + "/run" + std::to_string(run));
    const auto report = workspace.file("latency.json");
    // Direct mode: a batch run refuses the whiteboard (diddy-dbwriter is another process on the wire).
    const LoopSource source = prepare_loop_source(paths, workspace, "", false, options.estimator).source;
    // The same config for both: --own-threads overrides its shared_thread = true, as
    // `diddy-host --own-threads` is documented to.
    toml::table config = sim_loop_config(0.0, report, source, LoopVariant{});
    config.insert("batch", toml::table{{"goto", toml::array{kDestinationX, kDestinationY}}, {"within_s", kWithinSeconds}});
    const auto config_file = workspace.write_config(config);
    const auto log = workspace.file("bench_batch.log");

    std::vector<std::string> arguments = host_arguments(sim_loop_launch(paths, "bench_batch", "", config_file, log));
    arguments.insert(arguments.end(), {"--batch", workspace.file("batch.lcmlog").string()});
    if (!shared_thread) arguments.push_back("--own-threads");
    const auto started = std::chrono::steady_clock::now();
    const pid_t pid = spawn_logged(arguments, log);
    const int status = wait_for_exit(pid, kExitTimeout);
    const auto exited = std::chrono::steady_clock::now();
    if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        throw BenchError("the batch run " + exit_text(status) + "; its log: " + log.string());
    }
    RouteArrival arrival;
    try {
        arrival = parse_route_arrival(contents_of(log));
    } catch (const BenchError& error) {
        throw BenchError(std::string(error.what()) + "; the host's log: " + log.string());
    }
    check_thread_mode(log, shared_thread);

    BatchRun result;
    result.route_wall_s = arrival.wall_s;
    result.process_wall_s = std::chrono::duration<double>(exited - started).count();
    result.sim_s = arrival.robot_s;
    result.loop = read_loop_latency_report(report);
    return result;
}

}  // namespace diddy::bench
