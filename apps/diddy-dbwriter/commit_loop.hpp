#pragma once
// The writer thread: drains the ingest queue into the whiteboard with group commit, keeps
// sensor_loss up to date in the same transactions, and announces every commit (the
// thesis's READ_READY pulse, here db_commit_t, which names the whiteboard it is about).
// Task events go into the same transactions; every commit announces the highest task event
// stored, the dispatcher's receipt, so a transaction of resends alone is committed and
// announced too.
//
// Group commit: everything queued goes into one transaction, committed when the queue is
// drained or `batch` items (measurements and task events) are in it. With pulse_ms > 0 it
// commits every pulse_ms instead, whatever is queued then (the thesis's 200 ms pulse).
//
// Retention by age judges each row by its own clock: a wall-clock row against the writer's
// wall clock; a simulated-time row against the newest plausible simulated measurement time
// (runtime::TimeFollower), so that one measurement stamped far ahead cannot make every real
// row look old enough to delete.

#include "ingest_queue.hpp"
#include "loss_tracker.hpp"
#include "time_follower.hpp"
#include "whiteboard_writer.hpp"

#include <diddy/db_commit_t.hpp>
#include <diddy/refusals.hpp>

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <mutex>
#include <set>
#include <string>

namespace diddy::dbwriter {

struct CommitLoopSettings {
    std::size_t batch = 1000;
    int pulse_ms = 0;
    // Retention (0 = keep everything): the oldest rows go, a few at a time between commits.
    int64_t keep_rows = 0;
    int64_t keep_seconds = 0;      // older than their clock's now (see above) minus this
    int retention_batch = 500;     // measurements deleted per retention transaction
};

struct CommitLoopTotals {
    uint64_t measurements = 0;
    uint64_t transactions = 0;
    uint64_t restarts = 0;         // seqs that went back within a session
    uint64_t sessions = 0;         // sessions seen for the first time
    uint64_t deleted = 0;          // by retention
    int64_t lost = 0;              // seq gaps
    int64_t last_measurement_id = 0;
    uint64_t task_events = 0;      // stored, not counting resends
    int64_t last_task_event_id = 0;
    int64_t last_commit_wall_utime = 0;  // 0 before the first commit
};

class CommitLoop {
public:
    using Announce = std::function<void(const db_commit_t&)>;
    using WallClock = std::function<int64_t()>;  // microseconds since the epoch

    // refusals: where an implausible measurement time, and a task event that cannot be stored,
    // is counted (shown in the writer's status).
    CommitLoop(WhiteboardWriter& writer, IngestQueue& queue, CommitLoopSettings settings, Announce announce,
               Refusals& refusals, WallClock wall_clock);

    // Until the queue is closed and everything in it committed. Throws WriterError when a
    // write or commit fails (the transaction is rolled back; earlier commits stay).
    void run();

    // A copy, safe from any thread.
    CommitLoopTotals totals() const;
    int64_t lost_total() const { return totals().lost; }

private:
    void write(const Ingested& item);  // counts the measurements in n_measurements_
    void write(const measurement_t& measurement);
    void write(const task_event_t& event);
    void refuse(const task_event_t& event, const std::string& why);
    void commit_transaction();
    void retention_step();
    WhiteboardWriter::Retention retention() const;  // what retention deletes now

    WhiteboardWriter& writer_;
    IngestQueue& queue_;
    CommitLoopSettings settings_;
    Announce announce_;
    Refusals& refusals_;
    WallClock wall_clock_;
    LossTracker tracker_;
    runtime::TimeFollower sim_time_;         // the newest plausible simulated measurement time
    std::set<std::string> touched_sensors_;  // in the open transaction
    int64_t last_id_ = 0;
    int64_t last_task_event_id_ = 0;
    int32_t n_measurements_ = 0;             // in the open transaction
    uint64_t n_task_events_ = 0;             // stored in the open transaction
    int64_t newest_utime_ = INT64_MIN;       // of the open transaction's measurements: its db_commit_t.utime
    int64_t newest_event_utime_ = INT64_MIN; // of its task events: the utime when it has no measurement
    bool retention_idle_ = false;            // the last retention step found nothing to delete
    std::chrono::steady_clock::time_point last_idle_retention_{};
    mutable std::mutex totals_mutex_;
    CommitLoopTotals totals_;
};

}  // namespace diddy::dbwriter
