#pragma once
// Self-adaptation in real time (no sim time), two figures:
//
//   reaction   a host with the adaptation component and command_log; the rule
//              `DIDDY_BATTERY[bench].volts < 10` held 20 ms stops command_log, and clears (a
//              battery at 12 V) to start it again. The benchmark publishes the low battery,
//              stamped with the wall clock, and times from the end of the hold (stamp + 20 ms)
//              to the host's reply to the adaptation's request arriving on the bus (each trigger
//              after a random pause of up to 10 ms, so holds end at every phase of the check); then the
//              clear, timed from the high battery's publishing. The baseline, in the same run:
//              the benchmark's own stop/start requests to that host, request to reply.
//              Once with the default check_period_ms (10) and once with 1.
//   fallback   the sensor-fallback example (config/adaptation/sensor-fallback.toml) with the
//              simulator in real time and sensor A silent at 2 s: from the arrival of sensor
//              A's last raw sample to the arrival of mag_b's first measurement, with a 300 ms
//              hold. A fresh host per run.

#include "bench_setup.hpp"

#include <vector>

namespace diddy::bench {

struct ReactionMeasurement {
    int check_period_ms = 0;
    std::vector<double> fire_ms;   // hold over -> the host's reply to the stop
    std::vector<double> clear_ms;  // clearing battery published -> the host's reply to the start
};

struct AdaptationMeasurement {
    std::vector<double> baseline_ms;            // the benchmark's own stop/start round trips
    std::vector<ReactionMeasurement> reaction;  // one per check period
    std::vector<double> fallback_ms;            // per run
    std::vector<double> fallback_sim_ms;        // the same in the samples' own (simulated) utimes
};

AdaptationMeasurement measure_adaptation(const BenchPaths& paths, const BenchOptions& options, int port);

}  // namespace diddy::bench
