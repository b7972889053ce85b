#pragma once
// What a running process costs, read from /proc: its resident memory and its CPU time.

#include <sys/types.h>

#include <cstdint>

namespace diddy::bench {

struct MemoryUsage {
    int64_t rss_kib = 0;   // VmRSS
    int64_t peak_kib = 0;  // VmHWM, the highest RSS so far
    int threads = 0;
};

// Throws BenchError when the process is gone.
MemoryUsage memory_usage(pid_t pid);

// utime + stime of every thread of the process, in seconds (resolution: one clock tick, 10 ms).
double cpu_seconds(pid_t pid);

}  // namespace diddy::bench
