#pragma once
// diddy-nav-bench --localisation: what localisation against the map does for a long drive.
// The warehouse round (warehouse_round.hpp) once per seed with the pathfinder's `localise` off
// and once on, in-process in lockstep; per mode, the median and p99 over the seeds of the
// estimate's error at the end and at its worst, of the true robot's distance to the goal, of
// the time to arrive, and the CPU time per run (the difference, per range reading, is what
// localising costs). Writes localisation.json; prints the table for bench/README.md.

#include <cstdint>
#include <filesystem>
#include <string>

namespace diddy::navigation {

struct LocalisationBenchmarkOptions {
    std::filesystem::path output;
    std::string maps_dir;
    int runs = 20;
    std::uint64_t first_seed = 1;
};

// Returns the program's exit code (0).
int run_localisation_benchmark(const LocalisationBenchmarkOptions& options);

}  // namespace diddy::navigation
