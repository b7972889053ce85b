#pragma once
// sim_limit: the limit of the prototype run in lockstep (bench/limit/limit_loop.hpp): the same
// components' logic called in one thread, no bus, config/prototype-run.toml's values in direct
// mode. Every lockstep figure is set beside it as a fraction (results_report).

#include "bench_setup.hpp"

#include <cstdint>
#include <filesystem>
#include <vector>

namespace diddy::bench {

struct LimitRunFigures {
    bool arrived = false;
    double wall_s = 0;              // the whole loop, first step to arrival
    double sim_s = 0;               // robot time, first physical state to the one that shows the route over
    int64_t steps = 0;
    double speed_up = 0;            // robot time stepped over wall time: x real time
    double steps_per_second = 0;
    double truth_distance_m = 0;    // from the destination, at arrival
    double estimate_distance_m = 0;
    double step_p50_us = 0, step_p99_us = 0;  // this run's steps
};

struct LimitMeasurement {
    std::vector<LimitRunFigures> runs;
    std::vector<double> step_ns;  // every run's steps together
    double step_percentile_us(double percent) const;
    double median_speed_up() const;
    double median_steps_per_second() const;
};

// The prototype run's config file, config/prototype-run.toml of the source tree diddy-bench was built from.
std::filesystem::path prototype_config();

// One untimed run first (the caches, the allocator's first pages), then nothing: call
// add_limit_run once per run, between the lockstep scenarios' runs, so that they take turns.
void warm_up_limit(const std::filesystem::path& config);
void add_limit_run(LimitMeasurement& measurement, const std::filesystem::path& config);

}  // namespace diddy::bench
