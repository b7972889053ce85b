#include "commit_loop.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <limits>
#include <vector>

namespace diddy::dbwriter {

namespace {

using Clock = std::chrono::steady_clock;

// First ten, then every thousandth: a misbehaving sensor never floods the log.
bool worth_logging(uint64_t count) { return count <= 10 || count % 1000 == 0; }

}  // namespace

CommitLoop::CommitLoop(WhiteboardWriter& writer, IngestQueue& queue, CommitLoopSettings settings, Announce announce)
    : writer_(writer), queue_(queue), settings_(settings), announce_(std::move(announce)) {
    settings_.batch = std::max<std::size_t>(settings_.batch, 1);
    for (const auto& [sensor, loss] : writer_.stored_losses()) tracker_.resume(sensor, loss);
    last_id_ = writer_.last_measurement_id();
}

void CommitLoop::write(const measurement_t& measurement) {
    const SeqObservation seen = tracker_.observe(measurement.sensor, measurement.seq);
    if (seen.restarted && worth_logging(++totals_.restarts)) {
        spdlog::info("sensor {} started again: seq went from {} back to {} (not counted as loss; restart #{})",
                     measurement.sensor, seen.previous_seq, measurement.seq, totals_.restarts);
    }
    if (seen.lost > 0) {
        spdlog::debug("sensor {}: {} measurements lost before seq {}", measurement.sensor, seen.lost, measurement.seq);
    }
    last_id_ = writer_.insert(measurement);
    newest_utime_ = std::max(newest_utime_, measurement.utime);
    touched_sensors_.insert(measurement.sensor);
}

void CommitLoop::commit_transaction(int32_t n_measurements) {
    for (const auto& sensor : touched_sensors_) writer_.save_loss(sensor, *tracker_.find(sensor));
    writer_.commit();
    touched_sensors_.clear();
    totals_.measurements += static_cast<uint64_t>(n_measurements);
    totals_.transactions += 1;
    db_commit_t commit{};
    commit.utime = newest_utime_;
    commit.last_measurement_id = last_id_;
    commit.n_measurements = n_measurements;
    commit.lost_total = tracker_.lost_total();
    announce_(commit);
    retention_idle_ = false;
}

void CommitLoop::retention_step() {
    if (settings_.keep_rows <= 0 && settings_.keep_seconds <= 0) return;
    const int64_t keep_after_utime =
        settings_.keep_seconds > 0 && newest_utime_ > 0 ? newest_utime_ - settings_.keep_seconds * 1000000 : 0;
    if (settings_.keep_rows <= 0 && keep_after_utime <= 0) return;
    const int deleted = writer_.delete_oldest(settings_.keep_rows, keep_after_utime, settings_.retention_batch);
    totals_.deleted += static_cast<uint64_t>(deleted);
    retention_idle_ = deleted == 0;
}

namespace {
constexpr int kCheckpointPages = 1000;
}  // namespace

void CommitLoop::run() {
    std::vector<measurement_t> batch;
    auto next_pulse = Clock::now() + std::chrono::milliseconds(settings_.pulse_ms);
    try {
        while (true) {
            batch.clear();
            if (settings_.pulse_ms > 0) {
                queue_.wait_closed_until(next_pulse);
                next_pulse = std::max(next_pulse + std::chrono::milliseconds(settings_.pulse_ms), Clock::now());
                queue_.pop_now(batch, std::numeric_limits<std::size_t>::max());
            } else {
                queue_.pop_until(batch, settings_.batch, Clock::now() + std::chrono::milliseconds(200));
            }
            if (batch.empty()) {
                if (queue_.closed_and_empty()) break;
                if (!retention_idle_) retention_step();  // idle: catch up on retention
                continue;
            }
            writer_.begin();
            std::size_t n = 0;
            for (const auto& measurement : batch) {
                write(measurement);
                ++n;
            }
            // Group commit: keep taking what arrived meanwhile, up to the batch.
            while (settings_.pulse_ms <= 0 && n < settings_.batch) {
                batch.clear();
                queue_.pop_now(batch, settings_.batch - n);
                if (batch.empty()) break;
                for (const auto& measurement : batch) {
                    write(measurement);
                    ++n;
                }
            }
            commit_transaction(static_cast<int32_t>(n));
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
