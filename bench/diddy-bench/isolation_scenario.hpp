#pragma once
// Crash containment, two figures:
//
//   restart   one diddy-host with the tests' crasher (tests/components/crash_component.cpp,
//             built into BUILD/bench/components/crasher.so) isolated: `[crasher] isolated = true`,
//             `[crasher.isolation] restart_limit = 1000, stable_after_ms = 0`, so that every crash
//             is the first of its row and waits only restart_delay_ms (the default 50 ms; with the
//             defaults, restart_limit 5 and a doubling delay would end 50 crashes in a row early).
//             `--crashes` times (about 300 ms apart) diddy-bench publishes a command_t with x = 1
//             on TEST_CRASH (the crasher writes through a null pointer: SIGSEGV in its child host),
//             stamped with the wall clock just before, and waits for the host's DIDDY_HOST_STATUS
//             to show crasher ACTIVE in a new child host (a new child_pid). Crash to ACTIVE = that
//             entry's since_utime (the host's wall clock of entering ACTIVE) minus the send time.
//             The host publishes a status on every state change, so the states in between split it
//             by the host's own stamps: FAILED (the child's death noticed), INSTALLED (the delayed
//             restart begins), RESOLVED (a new diddy-child-host spawned, the library opened in it,
//             the component constructed), ACTIVE (the saved state restored, on_start).
//   memory    the crasher's child host (VmRSS, and Pss and private memory from smaps_rollup) and
//             its supervising host, then a second diddy-host before and after installing the same
//             crasher.so in-process: what isolation costs beside what the component costs.

#include "bench_setup.hpp"
#include "process_usage.hpp"

#include <string>
#include <vector>

namespace diddy::bench {

struct CrashRestart {
    double to_active_ms = 0;     // crash command published -> ACTIVE in a new child (since_utime)
    // By the host's stamps; -1 when a state in between was not seen on the bus.
    double to_failed_ms = -1;    // published -> FAILED: the command's trip, the segfault, the host noticing
    double delay_ms = -1;        // FAILED -> INSTALLED: restart_delay_ms and its timer
    double load_ms = -1;         // INSTALLED -> RESOLVED: spawn diddy-child-host, dlopen in it, construct
    double start_ms = -1;        // RESOLVED -> ACTIVE: restore the saved state, on_start
    int old_pid = 0, new_pid = 0;
    bool split() const { return to_failed_ms >= 0 && delay_ms >= 0 && load_ms >= 0 && start_ms >= 0; }
};

// One process's memory: VmRSS and threads from /proc/PID/status, Pss and private from smaps_rollup.
struct ProcessMemory {
    MemoryUsage status;
    SharedMemoryUsage shared;
};

struct IsolationMemory {
    int child_pid = 0;
    ProcessMemory child;         // the crasher's child host
    ProcessMemory supervisor;    // the diddy-host that supervises it (nothing else in it)
    ProcessMemory empty_host;    // a second diddy-host with no component
    ProcessMemory in_process;    // the same host once crasher.so runs in it, ACTIVE
};

struct IsolationMeasurement {
    // The settings of the run (the config's [crasher.isolation]).
    int64_t restart_delay_ms = 50;
    int64_t restart_limit = 1000;
    int64_t stable_after_ms = 0;
    std::vector<CrashRestart> crashes;
    int restarts_reported = 0;       // the status's `restarts` at the end
    std::string last_failure;        // the error of the last FAILED seen, e.g. the signal
    IsolationMemory memory;
};

IsolationMeasurement measure_isolation(const BenchPaths& paths, const BenchOptions& options, int port);

}  // namespace diddy::bench
