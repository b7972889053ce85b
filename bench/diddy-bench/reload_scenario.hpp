#pragma once
// Reload under traffic: one host runs a sender at the benchmark rate, a `witness` receiver
// and a `reloaded` receiver on the same channel. The benchmark reloads `reloaded` over and
// over (stop, unload, load, start) while the witness counts what it gets: a reload must
// not cost any other component a message.

#include "bench_setup.hpp"
#include "hop_samples.hpp"

#include <string>
#include <vector>

namespace diddy::bench {

struct ReloadMeasurement {
    std::vector<double> round_trip_ms;   // request sent to reply received
    std::vector<double> host_ms;         // the host's own "in X ms"
    int not_unmapped = 0;                // replies that warn the old library stayed mapped
    HopMeasurement witness;              // sender -> witness, over the whole run
    int64_t reloads_began_us = 0, reloads_ended_us = 0;  // CLOCK_MONOTONIC, as the samples' sent_us
};

// The witness's messages sent while reloads went on, or outside that time.
HopMeasurement witness_during_reloads(const ReloadMeasurement& measurement, bool during);

ReloadMeasurement measure_reloads(const BenchPaths& paths, const BenchOptions& options, int port);

// The X of "... in X ms ..." in a reload reply, or a negative number when it has none.
double reported_reload_ms(const std::string& reply_message);

}  // namespace diddy::bench
