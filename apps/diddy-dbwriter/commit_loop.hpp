#pragma once
// The writer thread: drains the ingest queue into the whiteboard with group commit, keeps
// sensor_loss up to date in the same transactions, and announces every commit (the
// thesis's READ_READY pulse, here db_commit_t).
//
// Group commit: everything queued goes into one transaction, committed when the queue is
// drained or `batch` measurements are in it. With pulse_ms > 0 it commits every pulse_ms
// instead, whatever is queued then (the thesis's 200 ms pulse).

#include "ingest_queue.hpp"
#include "loss_tracker.hpp"
#include "whiteboard_writer.hpp"

#include <diddy/db_commit_t.hpp>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <set>
#include <string>

namespace diddy::dbwriter {

struct CommitLoopSettings {
    std::size_t batch = 1000;
    int pulse_ms = 0;
    // Retention (0 = keep everything): the oldest rows go, a few at a time between commits.
    int64_t keep_rows = 0;
    int64_t keep_seconds = 0;      // older than the newest committed measurement's utime minus this
    int retention_batch = 500;     // measurements deleted per retention transaction
};

struct CommitLoopTotals {
    uint64_t measurements = 0;
    uint64_t transactions = 0;
    uint64_t restarts = 0;         // seqs that went back
    uint64_t deleted = 0;          // by retention
};

class CommitLoop {
public:
    using Announce = std::function<void(const db_commit_t&)>;

    CommitLoop(WhiteboardWriter& writer, IngestQueue& queue, CommitLoopSettings settings, Announce announce);

    // Until the queue is closed and everything in it committed. Throws WriterError when a
    // write or commit fails (the transaction is rolled back; earlier commits stay).
    void run();

    const CommitLoopTotals& totals() const { return totals_; }
    int64_t lost_total() const { return tracker_.lost_total(); }

private:
    void write(const measurement_t& measurement);
    void commit_transaction(int32_t n_measurements);
    void retention_step();

    WhiteboardWriter& writer_;
    IngestQueue& queue_;
    CommitLoopSettings settings_;
    Announce announce_;
    LossTracker tracker_;
    std::set<std::string> touched_sensors_;  // in the open transaction
    int64_t last_id_ = 0;
    int64_t newest_utime_ = 0;
    bool retention_idle_ = false;            // the last retention step found nothing to delete
    CommitLoopTotals totals_;
};

}  // namespace diddy::dbwriter
