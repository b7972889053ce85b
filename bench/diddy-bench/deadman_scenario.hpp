#pragma once
// The ThunderBorg driver's deadman in real processes: one diddy-host with the fake world and
// the thunderborg driver on the fake bus "fake:robot". Each trial the benchmark publishes
// DIDDY_ENGINE_POWER (100, 100) at 100 Hz until DIDDY_FAKE_MOTORS (the fake world's board,
// every 10 ms) shows both motors running and about 300 ms have passed, then stops; the
// reaction runs from the last publish to the arrival of the first DIDDY_FAKE_MOTORS with both
// motors at 0, wall clock. The driver's deadman_ms is 250, ticked every control_period_ms (10).

#include "bench_setup.hpp"

#include <vector>

namespace diddy::bench {

struct DeadmanMeasurement {
    int64_t deadman_ms = 250;
    int64_t control_period_ms = 10;
    std::vector<double> reaction_ms;  // per trial
    int failsafe_trips = 0;           // the board's own failsafe during the trials: 0 expected (the driver refreshes)
};

DeadmanMeasurement measure_deadman(const BenchPaths& paths, const BenchOptions& options, int port);

}  // namespace diddy::bench
