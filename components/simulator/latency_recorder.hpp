#pragma once
// Sensor-to-actuator latency: from publishing the samples of a step to the first engine power
// that carries their utime, on the steady clock.

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace diddy::simulator {

struct LatencySummary {
    std::size_t count = 0;
    int64_t p50_us = 0;
    int64_t p99_us = 0;
    int64_t max_us = 0;
};

class LatencyRecorder {
public:
    using SteadyTime = std::chrono::steady_clock::time_point;

    // Samples whose answer never came are forgotten past this many.
    static constexpr std::size_t max_pending = 10000;

    void sample_published(int64_t utime, SteadyTime at);
    // Records a latency when this is the first power with the utime of a published sample.
    void power_arrived(int64_t utime, SteadyTime at);

    LatencySummary summary() const;  // nearest-rank percentiles

private:
    std::map<int64_t, SteadyTime> pending_;
    std::vector<int64_t> latencies_us_;
};

// The latency report file: {"count", "p50_us", "p99_us", "max_us", "lockstep_timeouts", "clamped_powers"}.
std::string latency_report_json(const LatencySummary& latency, uint64_t lockstep_timeouts, uint64_t clamped_powers);

}  // namespace diddy::simulator
