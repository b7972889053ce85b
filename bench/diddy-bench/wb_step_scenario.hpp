#pragma once
// The whiteboard step's floor, part by part (issue 24): what one lockstep step's round trip
// through diddy-dbwriter costs, and what of it each part costs, in one run.
//
// Over LCM, kWbSteps steps paced as lockstep paces them: diddy-bench publishes a step's two
// measurements (a magnetometer's and an accelerometer's shape) to a real diddy-dbwriter,
// waits for the DIDDY_DB_COMMIT that covers both, reads them as the pathfinder does
// (WhiteboardSource::on_commit, on the live file), and publishes the next step's at once.
// In-process, the same number of steps through the writer's own logic: the IngestQueue to the
// CommitLoop on its thread and back (the writer's hand-off, without the bus), and the
// WhiteboardWriter's transaction alone, its COMMIT timed apart. Then the pathfinder's read
// again, and the reader's query alone, on the finished file. The first kWbStepWarmup steps of
// each are not measured.

#include "bench_setup.hpp"
#include "dbwriter_process.hpp"

#include <cstdint>
#include <vector>

namespace diddy::bench {

inline constexpr int64_t kWbSteps = 5000;  // about the prototype run's (4,963 steps of 10 ms)
inline constexpr int64_t kWbStepWarmup = 100;

struct PartFigures {
    int64_t measured = 0;
    double p50_us = 0, p99_us = 0;
    double mean_us = 0;  // what a run of many steps pays on average: the stalls (a checkpoint) included
};
PartFigures part_figures(const std::vector<double>& samples_us);

struct WhiteboardStep {
    int64_t steps = 0;
    int64_t timeouts = 0;          // steps whose covering commit did not come within 100 ms
    int64_t commits = 0;           // DIDDY_DB_COMMITs received over LCM
    int64_t file_rows = 0;         // measurements in the file the read ran on, at the end
    DbwriterTotals writer;         // its transactions: one per step, or more?
    PartFigures round_trip;        // (b) publish of a step's two -> the DB_COMMIT covering them arrives
    PartFigures one_commit, split; // of (b): the steps both of whose measurements one commit covered, and the rest
    PartFigures read;              // (d) WhiteboardSource::on_commit of that commit, live file
    PartFigures step;              // (b) + (d), per step: the whiteboard's part of a lockstep step
    PartFigures handoff;           // in-process: push of two -> the CommitLoop's announce, seen on the pushing thread
    int64_t handoff_transactions = 0;
    PartFigures transaction;       // (c) begin, two inserts, two sensor_loss, commit: WhiteboardWriter alone
    PartFigures commit;            // of (c), the COMMIT
    PartFigures finished_read;     // (d) again, on the finished file (no commit in between)
    PartFigures query;             // of that, WhiteboardReader::read_between alone
};

WhiteboardStep measure_whiteboard_step(const BenchPaths& paths, int port);

}  // namespace diddy::bench
