#include "commit_loop.hpp"

#include <diddy/channels.hpp>
#include <diddy/log_throttle.hpp>

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <limits>
#include <vector>

namespace diddy::dbwriter {

namespace {

using SteadyClock = std::chrono::steady_clock;
constexpr int kCheckpointPages = 1000;

}  // namespace

CommitLoop::CommitLoop(WhiteboardWriter& writer, IngestQueue& queue, CommitLoopSettings settings, Announce announce,
                       Refusals& refusals, WallClock wall_clock)
    : writer_(writer),
      queue_(queue),
      settings_(settings),
      announce_(std::move(announce)),
      refusals_(refusals),
      wall_clock_(std::move(wall_clock)) {
    settings_.batch = std::max<std::size_t>(settings_.batch, 1);
    for (const auto& [sensor, loss] : writer_.stored_losses()) tracker_.resume(sensor, loss);
    last_id_ = writer_.last_measurement_id();
    totals_.last_measurement_id = last_id_;
    last_task_event_id_ = writer_.last_task_event_id();
    totals_.last_task_event_id = last_task_event_id_;
}

CommitLoopTotals CommitLoop::totals() const {
    std::lock_guard lock(totals_mutex_);
    return totals_;
}

void CommitLoop::write(const measurement_t& measurement) {
    const SeqObservation seen = tracker_.observe(measurement.sensor, measurement.session, measurement.seq);
    if (seen.new_session) {
        uint64_t sessions;
        {
            std::lock_guard lock(totals_mutex_);
            sessions = ++totals_.sessions;
        }
        if (worth_logging(sessions)) {
            spdlog::info("sensor {}: session {} from seq {} (a sensor that started, or another run on this bus; "
                         "its numbers are counted apart; {} sessions so far)",
                         measurement.sensor, measurement.session, measurement.seq, sessions);
        }
    }
    if (seen.restarted) {
        uint64_t restarts;
        {
            std::lock_guard lock(totals_mutex_);
            restarts = ++totals_.restarts;
        }
        if (worth_logging(restarts)) {
            spdlog::info("sensor {} started again: seq went from {} back to {} (not counted as loss; restart #{})",
                         measurement.sensor, seen.previous_seq, measurement.seq, restarts);
        }
    }
    if (seen.lost > 0) {
        spdlog::debug("sensor {}: {} measurements lost before seq {}", measurement.sensor, seen.lost, measurement.seq);
    }
    if (measurement.sim_time &&
        sim_time_.offer(measurement.utime) == runtime::TimeFollower::Verdict::implausible) {
        refusals_.implausible(channel::measurement, "as the whiteboard's time: " + sim_time_.refusal());
    }
    last_id_ = writer_.insert(measurement);
    newest_utime_ = std::max(newest_utime_, measurement.utime);  // of this transaction
    touched_sensors_.insert(measurement.sensor);
}

void CommitLoop::write(const task_event_t& event) {
    newest_event_utime_ = std::max(newest_event_utime_, event.utime);
    switch (writer_.store_task_event(event)) {
    case WhiteboardWriter::TaskEventOutcome::stored:
        last_task_event_id_ = std::max(last_task_event_id_, event.event_id);
        ++n_task_events_;
        break;
    case WhiteboardWriter::TaskEventOutcome::resent:
        break;  // stored before: the commit's announcement is its receipt again
    case WhiteboardWriter::TaskEventOutcome::early:
        break;  // the one before it was lost on the way: both come again, in order
    case WhiteboardWriter::TaskEventOutcome::unknown_task:
        refuse(event, "the whiteboard holds no task " + std::to_string(event.task_id) +
                          ": its \"submitted\" event never came (the dispatcher must send that one first; "
                          "or it follows another whiteboard)");
        break;
    case WhiteboardWriter::TaskEventOutcome::bad_id:
        refuse(event, "its ids must be positive");
        break;
    }
}

void CommitLoop::refuse(const task_event_t& event, const std::string& why) {
    log_implausible(refusals_, *spdlog::default_logger(), channel::task_event,
                    "task event " + std::to_string(event.event_id) + " (" + event.event + ") of task " +
                        std::to_string(event.task_id) + " not stored: " + why);
}

void CommitLoop::write(const Ingested& item) {
    if (const auto* measurement = std::get_if<measurement_t>(&item)) {
        write(*measurement);
        ++n_measurements_;
    } else {
        write(std::get<task_event_t>(item));
    }
}

void CommitLoop::commit_transaction() {
    for (const auto& sensor : touched_sensors_) writer_.save_loss(sensor, *tracker_.find(sensor));
    writer_.commit();
    touched_sensors_.clear();
    {
        std::lock_guard lock(totals_mutex_);
        totals_.measurements += static_cast<uint64_t>(n_measurements_);
        totals_.transactions += 1;
        totals_.lost = tracker_.lost_total();
        totals_.last_measurement_id = last_id_;
        totals_.task_events += n_task_events_;
        totals_.last_task_event_id = last_task_event_id_;
        totals_.last_commit_wall_utime = wall_clock_();
    }
    db_commit_t commit{};
    commit.utime = newest_utime_ != INT64_MIN ? newest_utime_ : newest_event_utime_;
    commit.last_measurement_id = last_id_;
    commit.n_measurements = n_measurements_;
    commit.lost_total = tracker_.lost_total();
    commit.whiteboard_id = writer_.whiteboard_id();
    commit.database = writer_.file().string();
    commit.last_task_event_id = last_task_event_id_;
    announce_(commit);
    newest_utime_ = newest_event_utime_ = INT64_MIN;  // one forged time must not stamp every later commit
    n_measurements_ = 0;
    n_task_events_ = 0;
    retention_idle_ = false;
}

WhiteboardWriter::Retention CommitLoop::retention() const {
    WhiteboardWriter::Retention retention;
    retention.keep_rows = settings_.keep_rows;
    if (settings_.keep_seconds > 0) {
        retention.by_age = true;
        const int64_t keep_us = settings_.keep_seconds * 1'000'000;
        // Wall-clock rows by the writer's own clock; sim-time rows by the newest plausible
        // simulated time (none yet: they stay).
        retention.wall_cutoff = wall_clock_() - keep_us;
        if (auto sim_now = sim_time_.now()) retention.sim_cutoff = std::max<int64_t>(1, *sim_now - keep_us);
    }
    return retention;
}

void CommitLoop::retention_step() {
    if (settings_.keep_rows <= 0 && settings_.keep_seconds <= 0) return;
    const int deleted = writer_.delete_oldest(retention(), settings_.retention_batch);
    {
        std::lock_guard lock(totals_mutex_);
        totals_.deleted += static_cast<uint64_t>(deleted);
    }
    retention_idle_ = deleted == 0;
}

void CommitLoop::run() {
    std::vector<Ingested> batch;
    auto next_pulse = SteadyClock::now() + std::chrono::milliseconds(settings_.pulse_ms);
    try {
        while (true) {
            batch.clear();
            if (settings_.pulse_ms > 0) {
                queue_.wait_closed_until(next_pulse);
                next_pulse = std::max(next_pulse + std::chrono::milliseconds(settings_.pulse_ms), SteadyClock::now());
                queue_.pop_now(batch, std::numeric_limits<std::size_t>::max());
            } else {
                queue_.pop_until(batch, settings_.batch, SteadyClock::now() + std::chrono::milliseconds(200));
            }
            if (batch.empty()) {
                if (queue_.closed_and_empty()) break;
                // Idle: catch up on retention; by age, rows keep growing old while nothing comes.
                const auto now = SteadyClock::now();
                if (!retention_idle_ || (settings_.keep_seconds > 0 && now - last_idle_retention_ >= std::chrono::seconds(1))) {
                    last_idle_retention_ = now;
                    retention_step();
                }
                continue;
            }
            writer_.begin();
            std::size_t n = 0;
            for (const auto& item : batch) {
                write(item);
                ++n;
            }
            // Group commit: keep taking what arrived meanwhile, up to the batch.
            while (settings_.pulse_ms <= 0 && n < settings_.batch) {
                batch.clear();
                queue_.pop_now(batch, settings_.batch - n);
                if (batch.empty()) break;
                for (const auto& item : batch) {
                    write(item);
                    ++n;
                }
            }
            commit_transaction();
            retention_step();
            // SQLite's own threshold, taken when nothing waits; under sustained load, later.
            if (writer_.wal_pages() >= (queue_.empty() ? kCheckpointPages : 10 * kCheckpointPages)) {
                writer_.checkpoint();
            }
        }
    } catch (...) {
        if (writer_.in_transaction()) writer_.rollback();
        throw;
    }
}

}  // namespace diddy::dbwriter
