#pragma once
// diddy-nav-bench --shoves: an estimate knocked off the map, and whether it comes back. The
// warehouse round (warehouse_round.hpp), one seed, with the true robot moved without its wheels
// turning (a push from another robot, which the estimator is not told) at four points of the
// drive (the road, aisle 8, the cross aisle, the road again), by 0.13, 0.2 and 0.3 m east and
// north; each once with the pathfinder's relocalise (relocalise.hpp) and once without
// (`relocalise_after_refusals = 0`). Per shove: the estimate's worst error from 10 s after it on,
// whether the robot arrived, and its contacts. Prints the table for bench/README.md.

#include <cstdint>
#include <string>

namespace diddy::navigation {

struct ShoveBenchmarkOptions {
    std::string maps_dir;
    std::uint64_t seed = 2;
};

// Returns the program's exit code (0).
int run_shove_benchmark(const ShoveBenchmarkOptions& options);

}  // namespace diddy::navigation
