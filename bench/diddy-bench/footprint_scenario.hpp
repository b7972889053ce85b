#pragma once
// The cost of an idle host: RSS and CPU of a diddy-host with 8 idle components
// (command_log.so loaded 8 times, idle1..idle8), and of one with none for comparison,
// both measured over the same idle window with nobody else on their bus.

#include "bench_setup.hpp"
#include "process_usage.hpp"

#include <string>
#include <vector>

namespace diddy::bench {

struct HostFootprint {
    std::string description;
    int components = 0;
    MemoryUsage memory;         // at the end of the window
    double cpu_percent_stat = 0;   // of one core over the window, from utime + stime
    double cpu_percent_clock = 0;  // the same from the process CPU clock, finer than 10 ms ticks
};

constexpr int kIdleComponents = 8;

std::vector<HostFootprint> measure_footprint(const BenchPaths& paths, const BenchOptions& options, int port);

}  // namespace diddy::bench
