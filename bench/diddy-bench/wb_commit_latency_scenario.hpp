#pragma once
// Commit latency: from publishing a measurement to the DIDDY_DB_COMMIT that makes it
// readable. For each rate of --wb-commit-rates, a fresh diddy-dbwriter and database;
// diddy-bench publishes whiteboard measurements stamped with CLOCK_MONOTONIC for
// --wb-commit-seconds and stamps every db_commit_t as it arrives. Afterwards it reads the
// file: a row's latency is the arrival of the first commit whose last_measurement_id covers
// its id, minus its utime (the stamp). The first kCommitWarmup are not measured.

#include "bench_setup.hpp"
#include "dbwriter_process.hpp"

#include <vector>

namespace diddy::bench {

inline constexpr int64_t kCommitWarmup = 10;

struct CommitLatency {
    double rate_hz = 0;
    int64_t published = 0;
    int64_t stored = 0;
    int64_t commits = 0;             // db_commit_t received
    int64_t measured = 0;
    int64_t uncovered = 0;           // stored rows no received commit covered (a lost announcement)
    double p50_us = 0, p99_us = 0, max_us = 0;
    DbwriterTotals writer;
};

std::vector<CommitLatency> measure_commit_latency(const BenchPaths& paths, const BenchOptions& options, int port);

}  // namespace diddy::bench
