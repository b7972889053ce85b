// diddy-bench: measures diddy's bus hop latency (one host, with in-host delivery and without,
// two hosts, against a raw LCM hop), its reload time and the losses around a reload, the
// footprint of an idle host, and the simulation loop: the prototype run's limit (its
// components' logic in one thread, no bus) and its speed-up in lockstep (direct and through
// the whiteboard, in-host delivery on and off, one shared thread and a thread per component)
// and as a batch run (shared and own threads), its sensor-to-actuator latency in real time
// (on, own threads, off); and the whiteboard: diddy-dbwriter's
// ingest rate (over LCM, and its logic in-process) beside raw SQLite's, its commit latency,
// and what whiteboard mode adds to the loop's latency; and the Raspberry Pi's drivers on the
// fakes: their I2C traffic per control step (in-process) and the motor deadman's reaction
// time (in a real host); and crash containment: the hop to an isolated receiver, an isolated
// component's crash-to-ACTIVE restart, and what its child host costs in memory.
// It reports figures and never fails on a missed goal: it is not a test.
//
//   bench/run.sh [--quick] [diddy-bench options]     builds, then runs this in a private network
//   build-bench/bin/diddy-bench --help

#include "deadman_scenario.hpp"
#include "footprint_scenario.hpp"
#include "hop_scenario.hpp"
#include "hw_io_scenario.hpp"
#include "isolation_scenario.hpp"
#include "raw_lcm_hop.hpp"
#include "reload_scenario.hpp"
#include "results_report.hpp"
#include "sim_latency_scenario.hpp"
#include "sim_limit_scenario.hpp"
#include "sim_lockstep_scenario.hpp"
#include "sim_whiteboard_scenario.hpp"
#include "sqlite_raw_scenario.hpp"
#include "wb_commit_latency_scenario.hpp"
#include "wb_ingest_lcm_scenario.hpp"
#include "wb_ingest_scenario.hpp"
#include "wb_step_scenario.hpp"

#include <CLI/CLI.hpp>

#include <unistd.h>

#include <algorithm>
#include <ctime>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>

using namespace diddy::bench;
namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kScenarios = {
    "raw", "one_host", "one_host_lcm", "one_host_shared", "two_hosts", "isolated_hop", "reload", "footprint",
    "sim_limit", "sim_lockstep", "sim_lockstep_lcm", "sim_lockstep_own", "sim_lockstep_whiteboard",
    "sim_lockstep_whiteboard_lcm", "sim_lockstep_whiteboard_own", "sim_batch", "sim_batch_own",
    "sim_latency", "sim_latency_own", "sim_latency_lcm",
    "sqlite_raw", "wb_ingest", "wb_ingest_lcm", "wb_commit_latency", "wb_step", "sim_whiteboard",
    "adaptation", "hw_io", "deadman", "isolation"};

// The lockstep scenarios: the prototype run direct and through the whiteboard, each with
// in-host delivery on (the default) and off, and on with a thread per component (one shared
// thread is the default). They take turns run by run, as the hops do.
struct LockstepScenario {
    std::string name;
    LoopVariant variant;
    int port;
};

// The benchmark's multicast must never reach a real network: run.sh gives it a network
// namespace whose only interface is lo. Anything else there means it runs outside one.
std::vector<std::string> interfaces_other_than_lo() {
    std::ifstream devices("/proc/net/dev");
    std::vector<std::string> others;
    std::string line;
    while (std::getline(devices, line)) {
        const auto colon = line.find(':');
        if (colon == std::string::npos) continue;
        const auto begin = line.find_first_not_of(' ');
        const std::string name = line.substr(begin, colon - begin);
        if (name != "lo") others.push_back(name);
    }
    return others;
}

std::string first_line_of(const std::string& path) {
    std::ifstream file(path);
    std::string line;
    std::getline(file, line);
    return line;
}

std::string local_time_now() {
    const std::time_t now = std::time(nullptr);
    char text[64];
    std::strftime(text, sizeof text, "%Y-%m-%d %H:%M %Z", std::localtime(&now));
    return text;
}

// diddy-bench lives in BUILD/bin/.
fs::path build_directory_of_this_program() { return fs::canonical("/proc/self/exe").parent_path().parent_path(); }

// Runs one scenario, recording why it could not run instead of giving up on the others.
void run_scenario(BenchResults& results, const std::string& name, const std::string& detail,
                  const std::function<void()>& scenario) {
    std::cerr << "diddy-bench: " << name << detail << " ..." << std::endl;
    try {
        scenario();
    } catch (const std::exception& error) {
        results.failed[name] = error.what();
        std::cerr << "diddy-bench: " << name << " could not run: " << error.what() << std::endl;
    }
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"diddy-bench: bus hop latency, reload time and idle footprint of diddy, with a raw LCM hop as "
                 "the baseline, the simulation loop's lockstep speed-up and real-time latency, and an isolated "
                 "component's hop, restart and memory. Run it through "
                 "bench/run.sh, which keeps its traffic in a private network."};
    BenchOptions options;
    std::vector<std::string> scenarios = kScenarios;
    fs::path build = build_directory_of_this_program();
    std::optional<fs::path> results_file;
    bool allow_shared_network = false;
    int64_t pause_ms = options.pause_between_reloads.count();
    // The last of a repeated option wins: `run.sh --quick --reloads 50` means 50.
    app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
    app.add_option("--messages", options.messages, "messages measured per hop")->check(CLI::PositiveNumber)
        ->capture_default_str();
    app.add_option("--rounds", options.rounds, "turns the hops take, each with messages/rounds")
        ->check(CLI::PositiveNumber)->capture_default_str();
    app.add_option("--warmup", options.warmup, "messages sent before them and not measured")->capture_default_str();
    app.add_option("--rate", options.rate_hz, "messages per second of every sender")
        ->check(CLI::Range(1.0, 20000.0))->capture_default_str();
    app.add_option("--reloads", options.reloads, "reloads to time")->capture_default_str();
    app.add_option("--reload-pause-ms", pause_ms, "pause between two reloads")->capture_default_str();
    app.add_option("--idle-seconds", options.idle_seconds, "the idle window of the footprint")->capture_default_str();
    app.add_option("--estimator", options.estimator, "the pathfinder's estimator in the simulation loop's scenarios")
        ->check(CLI::IsMember({"fused", "dead_reckoning"}));
    app.add_option("--lockstep-runs", options.lockstep_runs,
                   "prototype runs in lockstep per sim_lockstep* and sim_batch* scenario, each in a fresh host, and "
                   "of sim_limit")
        ->check(CLI::PositiveNumber)->capture_default_str();
    app.add_option("--latency-seconds", options.latency_seconds, "the real-time loop's window")
        ->check(CLI::PositiveNumber)->capture_default_str();
    app.add_option("--wb-measurements", options.wb_measurements,
                   "measurements written by raw SQLite and by the dbwriter's logic in-process")
        ->check(CLI::PositiveNumber)->capture_default_str();
    app.add_option("--wb-rates", options.wb_rates, "the LCM ingest steps, measurements per second")
        ->check(CLI::Range(1.0, 1e6))->delimiter(',')->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
        ->capture_default_str();
    app.add_option("--wb-step-seconds", options.wb_step_seconds, "each LCM ingest step's publishing")
        ->check(CLI::PositiveNumber)->capture_default_str();
    app.add_option("--wb-commit-rates", options.wb_commit_rates, "the commit latency's rates, per second")
        ->check(CLI::Range(1.0, 20000.0))->delimiter(',')->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
        ->capture_default_str();
    app.add_option("--wb-commit-seconds", options.wb_commit_seconds, "each commit latency rate's window")
        ->check(CLI::PositiveNumber)->capture_default_str();
    app.add_option("--adaptation-triggers", options.adaptation_triggers, "adaptation fires timed per check period")
        ->check(CLI::PositiveNumber)->capture_default_str();
    app.add_option("--fallback-runs", options.fallback_runs, "real-time sensor fallbacks, each in a fresh host")
        ->check(CLI::PositiveNumber)->capture_default_str();
    app.add_option("--hw-io-seconds", options.hw_io_seconds, "hw_io's simulated 100 Hz control loop")
        ->check(CLI::PositiveNumber)->capture_default_str();
    app.add_option("--deadman-trials", options.deadman_trials, "deadman reactions timed")
        ->check(CLI::PositiveNumber)->capture_default_str();
    app.add_option("--crashes", options.crashes, "segfaults of the isolated crasher, each restarted and timed")
        ->check(CLI::PositiveNumber)->capture_default_str();
    app.add_option("--port", options.first_port, "UDP port of the first scenario; each takes the next")
        ->capture_default_str();
    app.add_option("--scenarios", scenarios, "which to run, e.g. raw,one_host or sim_limit,sim_batch,sim_batch_own")->check(CLI::IsMember(kScenarios))
        ->delimiter(',')->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)->capture_default_str();
    app.add_option("--build-dir", build, "where bin/diddy-host and the components are")->capture_default_str();
    app.add_option("--results", results_file, "Markdown file for the results (default: BUILD/bench/results.md)");
    app.add_flag("--allow-shared-network", allow_shared_network,
                 "run even where interfaces other than lo exist (traffic stays local with ttl=0, but a private "
                 "namespace is safer)");
    CLI11_PARSE(app, argc, argv);
    options.pause_between_reloads = std::chrono::milliseconds(pause_ms);

    if (const auto others = interfaces_other_than_lo(); !others.empty() && !allow_shared_network) {
        std::cerr << "diddy-bench: this network namespace has interfaces other than lo (" << others.front()
                  << ", ...); run it through bench/run.sh, which gives it a private one, or pass "
                     "--allow-shared-network\n";
        return 2;
    }

    const BenchPaths paths{build, build / "bench" / "runs"};
    const fs::path output = results_file.value_or(build / "bench" / "results.md");
    auto wanted = [&](const std::string& name) {
        return std::find(scenarios.begin(), scenarios.end(), name) != scenarios.end();
    };

    BenchResults results;
    results.options = options;
    results.started_at = local_time_now();
    results.load_before = first_line_of("/proc/loadavg");
    fs::remove_all(paths.work);  // no report of an earlier run can be read by mistake

    // The hops take turns, round after round, so that a busy spell of this shared machine
    // weighs on all of them alike and the ratios stay fair.
    const int raw_port = options.first_port, one_host_port = raw_port + 1, two_hosts_port = raw_port + 2;
    // Crash containment's ports come after every other scenario's (deadman's is raw_port + 12),
    // so that adding them moved none of the others.
    const int isolated_hop_port = raw_port + 13, isolation_port = raw_port + 14;
    // In-host delivery off, beside the same scenarios with it on: after isolation's, likewise.
    const int one_host_lcm_port = raw_port + 15, lockstep_lcm_port = raw_port + 16,
              lockstep_whiteboard_port = raw_port + 17, lockstep_whiteboard_lcm_port = raw_port + 18,
              latency_lcm_port = raw_port + 19;
    // A thread per component, beside the same scenarios with one shared thread: after those.
    const int lockstep_own_port = raw_port + 20, lockstep_whiteboard_own_port = raw_port + 21,
              latency_own_port = raw_port + 22, one_host_shared_port = raw_port + 23;
    // The whiteboard step's floor, part by part: after those.
    const int whiteboard_step_port = raw_port + 24;
    std::vector<HopMeasurement> raw_rounds, one_host_rounds, one_host_lcm_rounds, one_host_shared_rounds,
        two_hosts_rounds, isolated_rounds;
    for (int round = 1; round <= options.rounds; ++round) {
        const std::string of_round = " (round " + std::to_string(round) + " of " + std::to_string(options.rounds) + ")";
        if (wanted("raw") && !results.failed.count("raw LCM hop")) {
            run_scenario(results, "raw LCM hop", of_round, [&] {
                raw_rounds.push_back(measure_raw_lcm_hop(lcm_url_for_port(raw_port),
                                                         options.warmup + options.messages_per_round(),
                                                         options.rate_hz));
            });
        }
        if (wanted("one_host") && !results.failed.count("one-host hop")) {
            run_scenario(results, "one-host hop", of_round, [&] {
                one_host_rounds.push_back(measure_diddy_hop(paths, options, HopLayout::OneHost, one_host_port, round));
            });
        }
        if (wanted("one_host_lcm") && !results.failed.count("one-host hop, in-host delivery off")) {
            run_scenario(results, "one-host hop, in-host delivery off", of_round, [&] {
                one_host_lcm_rounds.push_back(
                    measure_diddy_hop(paths, options, HopLayout::OneHostLcm, one_host_lcm_port, round));
            });
        }
        if (wanted("one_host_shared") && !results.failed.count("one-host hop, one shared thread")) {
            run_scenario(results, "one-host hop, one shared thread", of_round, [&] {
                one_host_shared_rounds.push_back(
                    measure_diddy_hop(paths, options, HopLayout::OneHostShared, one_host_shared_port, round));
            });
        }
        if (wanted("two_hosts") && !results.failed.count("two-host hop")) {
            run_scenario(results, "two-host hop", of_round, [&] {
                two_hosts_rounds.push_back(
                    measure_diddy_hop(paths, options, HopLayout::TwoHosts, two_hosts_port, round));
            });
        }
        if (wanted("isolated_hop") && !results.failed.count("isolated hop")) {
            run_scenario(results, "isolated hop", of_round, [&] {
                isolated_rounds.push_back(
                    measure_diddy_hop(paths, options, HopLayout::Isolated, isolated_hop_port, round));
            });
        }
    }
    if (!raw_rounds.empty()) results.raw_lcm = summarize(raw_rounds, options.warmup);
    if (!one_host_rounds.empty()) results.one_host = summarize(one_host_rounds, options.warmup);
    if (!one_host_lcm_rounds.empty()) results.one_host_lcm = summarize(one_host_lcm_rounds, options.warmup);
    if (!one_host_shared_rounds.empty()) results.one_host_shared = summarize(one_host_shared_rounds, options.warmup);
    if (!two_hosts_rounds.empty()) results.two_hosts = summarize(two_hosts_rounds, options.warmup);
    if (!isolated_rounds.empty()) results.isolated_hop = summarize(isolated_rounds, options.warmup);

    int port = two_hosts_port + 1;  // one per scenario, so that none hears another's leftovers
    if (wanted("reload")) {
        run_scenario(results, "reload", "", [&] { results.reload = measure_reloads(paths, options, port); });
    }
    ++port;
    if (wanted("footprint")) {
        run_scenario(results, "footprint", "", [&] { results.footprint = measure_footprint(paths, options, port); });
    }
    ++port;
    const std::vector<LockstepScenario> lockstep_scenarios = {
        {"sim_lockstep", {.whiteboard = false, .in_host_delivery = true}, port},
        {"sim_lockstep_lcm", {.whiteboard = false, .in_host_delivery = false}, lockstep_lcm_port},
        {"sim_lockstep_own", {.whiteboard = false, .in_host_delivery = true, .shared_thread = false}, lockstep_own_port},
        {"sim_lockstep_whiteboard", {.whiteboard = true, .in_host_delivery = true}, lockstep_whiteboard_port},
        {"sim_lockstep_whiteboard_lcm", {.whiteboard = true, .in_host_delivery = false}, lockstep_whiteboard_lcm_port},
        {"sim_lockstep_whiteboard_own", {.whiteboard = true, .in_host_delivery = true, .shared_thread = false},
         lockstep_whiteboard_own_port},
    };
    std::vector<LockstepScenario> lockstep_wanted;
    for (const auto& scenario : lockstep_scenarios) {
        if (!wanted(scenario.name)) continue;
        lockstep_wanted.push_back(scenario);
        results.lockstep.push_back({scenario.name, scenario.variant, {}});
    }
    // The batch runs (no bus: no port) and the limit take their turns with them, run by run, so
    // that a busy spell weighs on all alike.
    for (const auto& [name, shared_thread] : {std::pair<std::string, bool>{"sim_batch", true}, {"sim_batch_own", false}}) {
        if (wanted(name)) results.batch.push_back({name, shared_thread, {}});
    }
    const fs::path limit_config = prototype_config();
    if (wanted("sim_limit")) {
        results.limit.emplace();
        run_scenario(results, "sim_limit", " (warm-up, untimed)", [&] { warm_up_limit(limit_config); });
    }
    for (int run = 1; run <= options.lockstep_runs; ++run) {
        const std::string of_run = " (run " + std::to_string(run) + " of " + std::to_string(options.lockstep_runs);
        if (results.limit && !results.failed.count("sim_limit")) {
            run_scenario(results, "sim_limit", of_run + ", one thread, no bus)",
                         [&] { add_limit_run(*results.limit, limit_config); });
        }
        for (std::size_t i = 0; i < lockstep_wanted.size(); ++i) {
            const LockstepScenario& scenario = lockstep_wanted[i];
            if (results.failed.count(scenario.name)) continue;
            run_scenario(results, scenario.name, of_run + ", " + scenario.variant.describe() + ")", [&] {
                results.lockstep[i].runs.push_back(
                    measure_lockstep_run(paths, options, scenario.port, scenario.variant, scenario.name, run));
            });
        }
        for (BatchSeries& series : results.batch) {
            if (results.failed.count(series.scenario)) continue;
            run_scenario(results, series.scenario,
                         of_run + ", a batch run, " + (series.shared_thread ? "one shared thread" : "--own-threads") + ")",
                         [&] {
                             series.runs.push_back(
                                 measure_batch_run(paths, options, series.shared_thread, series.scenario, run));
                         });
        }
    }
    ++port;
    std::ostringstream latency_window;
    latency_window << " (" << options.latency_seconds << " s)";
    if (wanted("sim_latency")) {
        run_scenario(results, "sim_latency", latency_window.str(),
                     [&] { results.loop_latency = measure_loop_latency(paths, options, port); });
    }
    if (wanted("sim_latency_own")) {
        run_scenario(results, "sim_latency_own", latency_window.str() + ", a thread per component", [&] {
            results.loop_latency_own = measure_loop_latency(paths, options, latency_own_port, "sim_latency_own",
                                                            {.whiteboard = false, .shared_thread = false});
        });
    }
    if (wanted("sim_latency_lcm")) {
        run_scenario(results, "sim_latency_lcm", latency_window.str() + ", in-host delivery off", [&] {
            results.loop_latency_lcm = measure_loop_latency(paths, options, latency_lcm_port, "sim_latency_lcm",
                                                            {.whiteboard = false, .in_host_delivery = false});
        });
    }
    ++port;
    // The whiteboard. Raw SQLite first: the in-process and LCM figures are set beside it.
    if (wanted("sqlite_raw")) {
        run_scenario(results, "sqlite_raw", " (" + std::to_string(options.wb_measurements) + " measurements)",
                     [&] { results.raw_sqlite = measure_raw_sqlite(paths, options); });
    }
    if (wanted("wb_ingest")) {
        run_scenario(results, "wb_ingest", " (" + std::to_string(options.wb_measurements) + " measurements)",
                     [&] { results.in_process_ingest = measure_in_process_ingest(paths, options); });
    }
    if (wanted("wb_ingest_lcm")) {
        run_scenario(results, "wb_ingest_lcm", " (" + std::to_string(options.wb_rates.size()) + " rates)",
                     [&] { results.lcm_ingest = measure_lcm_ingest(paths, options, port); });
    }
    ++port;
    if (wanted("wb_commit_latency")) {
        run_scenario(results, "wb_commit_latency", " (" + std::to_string(options.wb_commit_rates.size()) + " rates)",
                     [&] { results.commit_latency = measure_commit_latency(paths, options, port); });
    }
    if (wanted("wb_step")) {
        run_scenario(results, "wb_step", " (" + std::to_string(kWbSteps) + " steps, over LCM and in-process)",
                     [&] { results.whiteboard_step = measure_whiteboard_step(paths, whiteboard_step_port); });
    }
    ++port;
    if (wanted("sim_whiteboard")) {
        std::ostringstream window;
        window << " (direct, then whiteboard, " << options.latency_seconds << " s each)";
        run_scenario(results, "sim_whiteboard", window.str(),
                     [&] { results.whiteboard_loop = measure_whiteboard_loop_latency(paths, options, port); });
    }
    // sim_whiteboard takes port and port + 1 (direct, whiteboard): any scenario after it, port + 2.
    if (wanted("adaptation")) {
        run_scenario(results, "adaptation",
                     " (" + std::to_string(options.adaptation_triggers) + " triggers per check period, " +
                         std::to_string(options.fallback_runs) + " fallbacks)",
                     [&] { results.adaptation = measure_adaptation(paths, options, port + 2); });
    }
    // The Raspberry Pi's drivers: hw_io needs no bus; deadman takes port + 3.
    if (wanted("hw_io")) {
        std::ostringstream window;
        window << " (" << options.hw_io_seconds << " s of simulated 100 Hz control)";
        run_scenario(results, "hw_io", window.str(), [&] { results.hw_io = measure_hw_io(options); });
    }
    if (wanted("deadman")) {
        run_scenario(results, "deadman", " (" + std::to_string(options.deadman_trials) + " trials)",
                     [&] { results.deadman = measure_deadman(paths, options, port + 3); });
    }
    if (wanted("isolation")) {
        run_scenario(results, "isolation", " (" + std::to_string(options.crashes) + " crashes of an isolated component)",
                     [&] { results.isolation = measure_isolation(paths, options, isolation_port); });
    }
    results.load_after = first_line_of("/proc/loadavg");

    const std::string report = render_markdown(results);
    std::cout << report;
    fs::create_directories(output.parent_path());
    std::ofstream(output) << report;
    std::cerr << "diddy-bench: results in " << output.string() << "; hosts' logs and raw samples in "
              << paths.work.string() << std::endl;
    return results.failed.empty() ? 0 : 1;
}
