#pragma once
// What one hop scenario measured, and the figures made from it. Every scenario, the raw
// LCM baseline included, goes through summarize(), so all are computed the same way.

#include "percentile.hpp"  // the figures' percentile, for the hop scenarios and the report

#include <cstdint>
#include <filesystem>
#include <utility>
#include <vector>

namespace diddy::bench {

struct HopSample {
    int64_t seq;
    int64_t sent_us;     // the sender's stamp, CLOCK_MONOTONIC: comparable with this process's clock
    int64_t latency_us;
};

struct HopMeasurement {
    int64_t sent = 0;                // seq 0 .. sent-1
    std::vector<HopSample> received; // in arrival order
};

struct HopSummary {
    int64_t sent = 0;
    int64_t received = 0;            // distinct seqs, warm-up included
    int64_t lost = 0;                // sent - received
    int64_t measured = 0;            // samples past the warm-up that the percentiles are of
    double p50_us = 0, p99_us = 0, max_us = 0;
};

// Latency percentiles over the samples with seq >= warmup, pooled over the rounds; losses
// over all of them.
HopSummary summarize(const std::vector<HopMeasurement>& rounds, int64_t warmup);

// bench_sender's "sent N" file.
int64_t read_sent_count(const std::filesystem::path& file);
// bench_receiver's "seq sent_us latency_us" lines.
std::vector<HopSample> read_receiver_samples(const std::filesystem::path& file);

}  // namespace diddy::bench
