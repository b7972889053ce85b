#pragma once
// diddy-dbwriter's logic without the bus (diddy_dbwriter_logic): a feed thread does what the
// dbwriter's bus thread does, decoding measurement_t bytes (made before the clock starts) and
// pushing them into an IngestQueue, as fast as it can, while a CommitLoop with the dbwriter's
// default settings writes them with a WhiteboardWriter (WAL, synchronous NORMAL) on a fresh
// file. Timed from the first push to the return of the loop, which has committed them all.
// The queue holds them all, so that the figure is the writer's pace, not the queue's size.

#include "bench_setup.hpp"
#include "whiteboard_bench.hpp"

#include <cstddef>

namespace diddy::bench {

struct InProcessIngest {
    IngestRate rate;            // lost: pushes refused plus seqs not stored
    double feed_seconds = 0;    // the feed thread's time to decode and push them all
    int64_t transactions = 0;
    int64_t commits_announced = 0;
    std::size_t batch = 0;      // CommitLoopSettings::batch, the dbwriter's default
};

InProcessIngest measure_in_process_ingest(const BenchPaths& paths, const BenchOptions& options);

}  // namespace diddy::bench
