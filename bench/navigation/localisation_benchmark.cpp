#include "localisation_benchmark.hpp"

#include "fixed_text.hpp"
#include "percentile.hpp"
#include "warehouse_round.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <ctime>
#include <fstream>
#include <iostream>
#include <vector>

namespace diddy::navigation {
namespace {

using bench::fixed;
using bench::percentile;

// This thread's CPU time: the trial runs in it alone, so another process on the machine does
// not count (the wall clock would).
double cpu_seconds() {
    timespec now{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
    return static_cast<double>(now.tv_sec) + static_cast<double>(now.tv_nsec) / 1e9;
}

struct Mode {
    bool localise = false;
    std::vector<double> final_error, worst_error, goal_error, arrive, cpu;
    double range_readings = 0.0, used = 0.0, refused = 0.0, relocalised = 0.0;
    int finished = 0, contacts = 0;
};

std::string row(const char* name, const std::vector<double>& values, int digits, const char* unit) {
    return std::string("| ") + name + " | " + fixed(percentile(values, 50), digits) + " " + unit + " | " +
           fixed(percentile(values, 99), digits) + " " + unit + " |";
}

}  // namespace

int run_localisation_benchmark(const LocalisationBenchmarkOptions& options) {
    std::filesystem::create_directories(options.output);
    Mode modes[2];
    modes[1].localise = true;
    for (int run = 0; run < options.runs; ++run) {
        const uint64_t seed = options.first_seed + static_cast<uint64_t>(run);
        for (Mode& mode : modes) {
            const TrialSettings trial = warehouse_round(options.maps_dir, seed, mode.localise);
            const double before = cpu_seconds();
            const TrialResult result = run_trial(trial);
            mode.cpu.push_back(cpu_seconds() - before);
            mode.final_error.push_back(std::hypot(result.true_x - result.estimate_x, result.true_y - result.estimate_y));
            mode.worst_error.push_back(result.max_estimate_error_m);
            mode.goal_error.push_back(result.error_m);
            if (result.finished) mode.arrive.push_back(result.arrive_s);
            mode.finished += result.finished ? 1 : 0;
            mode.contacts += static_cast<int>(result.contacts);
            mode.range_readings += static_cast<double>(result.range_readings);
            mode.used += static_cast<double>(result.range_fixes.used);
            mode.refused += static_cast<double>(result.range_fixes.refused);
            mode.relocalised += static_cast<double>(result.range_fixes.relocalised);
        }
        if ((run + 1) % 5 == 0) std::cerr << "localisation: " << run + 1 << " of " << options.runs << " seeds\n";
    }
    nlohmann::json report = {{"runs", options.runs}, {"first_seed", options.first_seed}, {"modes", nlohmann::json::array()}};
    for (const Mode& mode : modes) {
        report["modes"].push_back({{"localise", mode.localise},
                                   {"finished", mode.finished},
                                   {"contacts", mode.contacts},
                                   {"final_error_median_m", percentile(mode.final_error, 50)},
                                   {"final_error_p99_m", percentile(mode.final_error, 99)},
                                   {"worst_error_median_m", percentile(mode.worst_error, 50)},
                                   {"worst_error_p99_m", percentile(mode.worst_error, 99)},
                                   {"goal_error_median_m", percentile(mode.goal_error, 50)},
                                   {"goal_error_p99_m", percentile(mode.goal_error, 99)},
                                   {"arrive_median_s", percentile(mode.arrive, 50)},
                                   {"cpu_median_s", percentile(mode.cpu, 50)},
                                   {"range_readings", mode.range_readings},
                                   {"used", mode.used},
                                   {"refused", mode.refused},
                                   {"relocalised", mode.relocalised}});
    }
    std::ofstream(options.output / "localisation.json") << report.dump(2) << "\n";

    std::cout << "The warehouse round, " << options.runs << " seeds (from " << options.first_seed
              << "), localise off and on; median and p99 over the seeds:\n\n";
    for (const Mode& mode : modes) {
        std::cout << "localise = " << (mode.localise ? "true" : "false") << ": " << mode.finished << " of " << options.runs
                  << " arrived, " << mode.contacts << " contacts\n\n| figure | median | p99 |\n|---|---|---|\n"
                  << row("the estimate's error at the end", mode.final_error, 3, "m") << "\n"
                  << row("the estimate's error at its worst", mode.worst_error, 3, "m") << "\n"
                  << row("the true robot to the goal", mode.goal_error, 3, "m") << "\n"
                  << row("time to arrive", mode.arrive, 1, "s") << "\n"
                  << row("CPU per run", mode.cpu, 3, "s") << "\n\n";
    }
    const Mode& off = modes[0];
    const Mode& on = modes[1];
    const double extra_us = (percentile(on.cpu, 50) - percentile(off.cpu, 50)) * options.runs /
                            std::max(1.0, on.range_readings) * 1e6;
    std::cout << "Range readings with localise on: " << fixed(on.used / std::max(1.0, on.range_readings) * 100.0, 1)
              << " % used, " << fixed(on.refused / std::max(1.0, on.range_readings) * 100.0, 1)
              << " % refused (the rest: no echo). CPU per run " << fixed(percentile(on.cpu, 50) / percentile(off.cpu, 50), 2)
              << "x of localise off, about " << fixed(extra_us, 1) << " us more per range reading. The estimate was "
              << "found off the map (relocalise) " << fixed(on.relocalised, 0) << " times in the " << options.runs
              << " runs.\n"
              << "Wrote " << (options.output / "localisation.json").string() << "\n";
    return 0;
}

}  // namespace diddy::navigation
