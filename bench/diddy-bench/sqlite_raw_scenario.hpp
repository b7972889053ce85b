#pragma once
// The raw SQLite limit on this machine, the whiteboard scenarios' baseline: the whiteboard's
// schema (core/whiteboard/schema.hpp) in a fresh file, WAL, synchronous NORMAL, foreign keys
// on as the writer has them, and nothing but prepared inserts (a measurement and its three
// loads) in transactions of kRawTransaction. The rows are made before the clock starts.

#include "bench_setup.hpp"
#include "whiteboard_bench.hpp"

namespace diddy::bench {

inline constexpr int64_t kRawTransaction = 10000;

IngestRate measure_raw_sqlite(const BenchPaths& paths, const BenchOptions& options);

}  // namespace diddy::bench
