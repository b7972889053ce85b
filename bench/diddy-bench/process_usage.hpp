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

// From /proc/PID/smaps_rollup: what the process's mappings hold in memory, shared pages
// split fairly (Pss: a page shared by n processes counts 1/n in each) and its own alone.
struct SharedMemoryUsage {
    int64_t rss_kib = 0;
    int64_t pss_kib = 0;
    int64_t private_kib = 0;  // Private_Clean + Private_Dirty: what would go with the process (USS)
};

// Throws BenchError when the process is gone or the file cannot be read.
SharedMemoryUsage shared_memory_usage(pid_t pid);

struct CpuTime {
    double stat_seconds = 0;   // utime + stime from /proc/PID/stat, in clock ticks (10 ms)
    double clock_seconds = 0;  // the process's CPU clock (clock_getcpuclockid), to the ns
};

// CPU used so far by every thread of the process. Throws BenchError when it is gone.
CpuTime cpu_time(pid_t pid);

}  // namespace diddy::bench
