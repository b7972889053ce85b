// diddy-nav-bench: how often the navigation arrives on realistic sensors. Runs the thesis's
// prototype run ((1, 1) facing east to (2.5, 3.5)) and a longer route (four waypoints around
// the arena) in lockstep, in-process (navigation_trial.hpp), once per seed, for each estimator,
// and reports the share of runs whose true final position is within the destination margin
// (0.10 m in x and in y), the median and p95 of the true final error, the median time to
// arrive and how many runs never declared arrival. It writes the figures as JSON and the
// trajectories of a typical run (the median error) and of the worst as CSV, for
// scripts/plot-navigation.py. A benchmark, not a test: it never fails on a missed goal.
// --batch runs each trial as a batch run of the real components in a diddy-host instead
// (batch_trial.hpp): the same figures, from the host's report, and no trajectories.
// --obstacles runs the benchmark on the shipped maps instead (obstacle_benchmark.hpp):
// random starts and goals, unknown boxes on the route, range sensors, as batch runs.
// --localisation runs a long drive round the warehouse with localisation against the map off
// and on (localisation_benchmark.hpp), in-process; --shoves the same drive with the robot pushed
// off its estimate, relocalising and not (shove_benchmark.hpp).
//
//   build/bin/diddy-nav-bench [--runs 100] [--sensors xloborg] [--output bench-results/navigation] [--batch]
//   build/bin/diddy-nav-bench --obstacles [--runs 100] [--maps maps/room.yaml ...] [--output bench-results/navigation]
//   build/bin/diddy-nav-bench --localisation [--runs 20] [--output bench-results/navigation]
//   build/bin/diddy-nav-bench --shoves [--first-seed 2]

#include "batch_trial.hpp"
#include "fixed_text.hpp"
#include "localisation_benchmark.hpp"
#include "shove_benchmark.hpp"
#include "navigation_trial.hpp"
#include "obstacle_benchmark.hpp"
#include "percentile.hpp"
#include "pathfinder_config.hpp"
#include "settings_from_config.hpp"  // the simulator's

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>

namespace fs = std::filesystem;
using diddy::bench::percentile;
using diddy::navigation::TrialResult;
using diddy::pathfinder::Waypoint;

namespace {

struct Route {
    std::string name;
    std::vector<Waypoint> waypoints;
};

const std::vector<Route> kRoutes = {
    {"prototype", {{2.5, 3.5}}},
    {"square", {{3.0, 1.0}, {3.0, 3.0}, {1.0, 3.0}, {1.0, 1.0}}},
};

diddy::Config config_of(const std::string& section, const std::string& text) {
    return diddy::Config(section, toml::parse(text));
}

void write_trajectory(const fs::path& path, const TrialResult& result) {
    std::ofstream file(path);
    file << "t_s,true_x,true_y,x,y,xx,xy,yy\n" << std::setprecision(9);
    for (const auto& p : result.trajectory) {
        file << p.t_s << ',' << p.true_x << ',' << p.true_y << ',' << p.x << ',' << p.y << ',' << p.xx << ',' << p.xy
             << ',' << p.yy << '\n';
    }
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"diddy-nav-bench: the navigation's success rate on realistic sensors, in-process in lockstep"};
    int runs = 100;
    uint64_t first_seed = 1;
    std::string sensors = "xloborg";
    std::string output = "bench-results/navigation";
    std::vector<std::string> estimators = {"fused", "dead_reckoning"};
    std::vector<std::string> simulator_keys, pathfinder_keys;
    app.option_defaults()->always_capture_default();  // --help shows each option's default
    app.add_option("--runs", runs, "seeds per route and estimator")->check(CLI::Range(1, 100000));
    app.add_option("--first-seed", first_seed, "the seeds are first-seed, first-seed + 1, ...");
    app.add_option("--sensors", sensors, "the simulator's sensor profile ([simulator] sensors)");
    app.add_option("--estimators", estimators, "which estimators to run")->delimiter(',');
    app.add_option("--output", output, "where the JSON and the trajectories go");
    app.add_option("--simulator-key", simulator_keys, "a [simulator] line to add, e.g. 'motor_speed_sd = 0.0' (repeatable)");
    app.add_option("--pathfinder-key", pathfinder_keys, "a [pathfinder] line to add, e.g. 'speed_scale_sd = 0.01' (repeatable)");
    bool batch = false;
    app.add_flag("--batch", batch,
                 "run each trial as a batch run (diddy-host --batch, beside this program) of the real components, "
                 "not in-process: the same figures, and no trajectories");
    bool obstacles = false;
    app.add_flag("--obstacles", obstacles,
                 "the benchmark on the shipped maps instead: --runs random starts and goals per map, and --runs more with "
                 "an unknown box across the route, as batch runs with range sensors (bench/README.md)");
    bool localisation = false;
    app.add_flag("--localisation", localisation,
                 "a drive round the warehouse instead, --runs seeds (20 unless given) with localisation against the map off "
                 "and on, in-process (bench/README.md)");
    bool shoves = false;
    app.add_flag("--shoves", shoves,
                 "the drive round the warehouse instead, with the robot pushed off its estimate 24 ways, relocalising and "
                 "not, in-process (seed --first-seed, 2 unless given; bench/README.md)");
    std::vector<std::string> maps;
    for (const auto& entry : fs::directory_iterator(DIDDY_MAPS_DIR))
        if (entry.path().extension() == ".yaml") maps.push_back(entry.path().string());
    std::sort(maps.begin(), maps.end());
    app.add_option("--maps", maps, "--obstacles: the map YAML files");
    CLI11_PARSE(app, argc, argv);
    const fs::path host = fs::read_symlink("/proc/self/exe").parent_path() / "diddy-host";
    if ((batch || obstacles) && !fs::exists(host)) {
        std::cerr << "diddy-nav-bench: --batch and --obstacles run " << host.string()
                  << ", which is not there: build it (scripts/build.sh)\n";
        return 2;
    }
    if (shoves) {
        diddy::navigation::ShoveBenchmarkOptions options;
        options.maps_dir = DIDDY_MAPS_DIR;
        options.seed = app.count("--first-seed") > 0 ? first_seed : 2;
        return diddy::navigation::run_shove_benchmark(options);
    }
    if (localisation) {
        diddy::navigation::LocalisationBenchmarkOptions options;
        options.output = output;
        options.maps_dir = DIDDY_MAPS_DIR;
        options.runs = app.count("--runs") > 0 ? runs : 20;
        options.first_seed = first_seed;
        return diddy::navigation::run_localisation_benchmark(options);
    }
    if (obstacles) {
        diddy::navigation::ObstacleBenchmarkOptions options;
        options.host = host;
        options.output = output;
        options.runs = runs;
        options.first_seed = first_seed;
        for (const std::string& map : maps) options.maps.push_back(map);
        try {
            return diddy::navigation::run_obstacle_benchmark(options);
        } catch (const std::exception& error) {
            std::cerr << "diddy-nav-bench: " << error.what() << "\n";
            return 2;
        }
    }

    fs::create_directories(output);
    nlohmann::json report = {{"sensors", sensors},
                             {"runs", runs},
                             {"first_seed", first_seed},
                             {"mode", batch ? "batch" : "in-process"},
                             {"results", nlohmann::json::array()}};
    const auto started = std::chrono::steady_clock::now();
    for (const Route& route : kRoutes) {
        for (const std::string& estimator : estimators) {
            std::vector<TrialResult> results;
            std::vector<uint64_t> seeds;
            for (int run = 0; run < runs; ++run) {
                const uint64_t seed = first_seed + static_cast<uint64_t>(run);
                diddy::navigation::TrialSettings trial;
                std::string simulator = "sensors = \"" + sensors + "\"\nseed = " + std::to_string(seed) + "\n";
                for (const std::string& key : simulator_keys) simulator += key + "\n";
                std::string pathfinder = "estimator = \"" + estimator + "\"\n";
                for (const std::string& key : pathfinder_keys) pathfinder += key + "\n";
                try {
                    // As a host would: a key the component does not read is refused, not ignored.
                    const diddy::Config simulator_table = config_of("simulator", simulator);
                    trial.simulator = diddy::simulator::settings_from_config(simulator_table);
                    const diddy::Config pathfinder_table = config_of("pathfinder", pathfinder);
                    trial.pathfinder = diddy::pathfinder::settings_from_config(pathfinder_table).logic;
                    for (const diddy::Config* table : {&simulator_table, &pathfinder_table}) {
                        if (const std::string problem = table->unknown_keys_problem(); !problem.empty()) {
                            throw diddy::ConfigError(problem);
                        }
                    }
                } catch (const std::exception& error) {
                    std::cerr << "diddy-nav-bench: " << error.what()
                              << " (here: the --sensors, --estimators, --simulator-key or --pathfinder-key option that set it)\n";
                    return 2;
                }
                trial.route = route.waypoints;
                if (batch) {
                    diddy::navigation::BatchTrialSettings run;
                    run.host = host;
                    run.folder = fs::path(output) / "batch-run";
                    run.simulator_lines = simulator;
                    run.pathfinder_lines = pathfinder;
                    run.magnetometer_offset_ut = diddy::navigation::calibrate_magnetometer(trial.simulator).offset_ut;
                    run.route = route.waypoints;
                    run.max_seconds = trial.max_seconds;
                    run.destination_margin_m = trial.pathfinder.navigation.destination_margin_m;
                    try {
                        results.push_back(diddy::navigation::run_batch_trial(run));
                    } catch (const std::exception& error) {
                        std::cerr << "diddy-nav-bench: seed " << seed << ": " << error.what() << "\n";
                        return 1;
                    }
                } else {
                    results.push_back(diddy::navigation::run_trial(trial));
                }
                seeds.push_back(seed);
                if ((run + 1) % 25 == 0) {
                    std::cerr << route.name << " / " << estimator << ": " << run + 1 << " of " << runs << " runs\n";
                }
            }
            std::vector<double> errors, arrivals;
            int within = 0, undeclared = 0;
            for (const TrialResult& r : results) {
                errors.push_back(r.error_m);
                if (r.finished) arrivals.push_back(r.arrive_s);
                within += r.within_margin ? 1 : 0;
                undeclared += r.declared ? 0 : 1;
            }
            // Typical: the run of median error; worst: the largest.
            std::vector<std::size_t> order(results.size());
            for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
            std::sort(order.begin(), order.end(), [&](auto a, auto b) { return results[a].error_m < results[b].error_m; });
            const std::size_t typical = order[order.size() / 2];
            const std::size_t worst = order.back();
            const std::string stem = route.name + "-" + estimator;
            if (!batch) {
                write_trajectory(fs::path(output) / (stem + "-typical.csv"), results[typical]);
                write_trajectory(fs::path(output) / (stem + "-worst.csv"), results[worst]);
            }
            const nlohmann::json line = {
                {"route", route.name},
                {"estimator", estimator},
                {"within_margin", within},
                {"runs", runs},
                {"error_median_m", percentile(errors, 50)},
                {"error_p95_m", percentile(errors, 95)},
                {"arrive_median_s", arrivals.empty() ? nlohmann::json(nullptr) : nlohmann::json(percentile(arrivals, 50))},
                {"finished", arrivals.size()},
                {"never_declared", undeclared},
                {"typical_seed", seeds[typical]},
                {"worst_seed", seeds[worst]},
                {"worst_error_m", results[worst].error_m},
            };
            report["results"].push_back(line);
            std::cout << std::left << std::setw(10) << route.name << std::setw(15) << estimator << std::right
                      << " within 0.10 m: " << std::setw(3) << within << "/" << runs << std::fixed << std::setprecision(3)
                      << "  error p50 " << percentile(errors, 50) << " m  p95 " << percentile(errors, 95)
                      << " m  arrive p50 " << std::setprecision(1)
                      << (arrivals.empty() ? std::string("-") : diddy::bench::fixed(percentile(arrivals, 50), 1) + " s") << " ("
                      << arrivals.size() << " finished)  never declared "
                      << undeclared << "  (worst: seed " << seeds[worst] << ", " << std::setprecision(3)
                      << results[worst].error_m << " m)\n";
        }
    }
    report["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    std::ofstream(fs::path(output) / "navigation.json") << report.dump(2) << "\n";
    std::cout << "took " << diddy::bench::fixed(report["seconds"].get<double>(), 1) << " s "
              << (batch ? "as batch runs" : "in-process") << "; wrote " << (fs::path(output) / "navigation.json").string();
    if (batch) {
        std::cout << " (no trajectories from batch runs: run without --batch for them)\n";
    } else {
        std::cout << " and the trajectories; plot them with scripts/plot-navigation.py " << output << "\n";
    }
    return 0;
}
