#pragma once
// Ingest over LCM into a real diddy-dbwriter: for each rate of --wb-rates, a fresh database
// and a fresh dbwriter, and diddy-bench publishing whiteboard measurements (three loads) on
// DIDDY_MEASUREMENT for --wb-step-seconds at that rate (paced against the clock: every
// measurement due is sent, in short bursts at high rates). Then it waits until the rows stop
// growing, stops the writer (SIGTERM: it commits what is queued) and counts the distinct
// seqs in the file against those published. diddy-bench only publishes: its socket never
// joins the group, so the writer is the only process woken by the traffic.

#include "bench_setup.hpp"
#include "dbwriter_process.hpp"

#include <vector>

namespace diddy::bench {

inline constexpr double kPaceSlackSeconds = 0.05;

struct LcmIngestStep {
    double rate_hz = 0;              // asked
    int64_t published = 0;           // lcm_publish calls that succeeded
    int64_t publish_failures = 0;
    double publish_seconds = 0;
    int64_t stored = 0;              // distinct seqs in the file
    int64_t backlog_at_end = 0;      // published minus rows committed when the last was published
    double drain_seconds = 0;        // from the last publish until the rows stopped growing
    double writer_cpu_percent = 0;   // of a core, from the first publish to the end of the drain wait
    int64_t kernel_drops = 0;        // RcvbufErrors during the step
    DbwriterTotals writer;           // its own count at exit
    int64_t lost() const { return published - stored; }
    // Sustained: nothing lost, and the writer kept pace (readable within kPaceSlack of the
    // last publish), so the queues did not grow: the step could go on as long as wanted.
    bool sustained() const { return lost() == 0 && publish_failures == 0 && drain_seconds <= kPaceSlackSeconds; }
    // The writer's pace over the step: stored over publishing plus draining.
    double written_hz() const {
        return publish_seconds + drain_seconds > 0 ? static_cast<double>(stored) / (publish_seconds + drain_seconds) : 0;
    }
    double achieved_hz() const { return publish_seconds > 0 ? static_cast<double>(published) / publish_seconds : 0; }
};

std::vector<LcmIngestStep> measure_lcm_ingest(const BenchPaths& paths, const BenchOptions& options, int port);

}  // namespace diddy::bench
