#include "writer_status.hpp"

#include "bus_name.hpp"
#include "refusals_message.hpp"
#include "wall_clock.hpp"

#include <diddy/channels.hpp>
#include <diddy/dbwriter_status_t.hpp>

#include <spdlog/spdlog.h>

#include <unistd.h>

namespace diddy::dbwriter {

namespace {

constexpr auto kRateWindow = std::chrono::seconds(5);

}  // namespace

WriterStatus::WriterStatus(runtime::Bus& bus, const CommitLoop& loop, const IngestQueue& queue,
                           const WhiteboardWriter& writer, const CommitLoopSettings& settings)
    : bus_(bus),
      loop_(loop),
      queue_(queue),
      name_(runtime::default_bus_name()),
      database_(writer.file().string()),
      whiteboard_id_(writer.whiteboard_id()),
      keep_rows_(settings.keep_rows),
      keep_seconds_(settings.keep_seconds) {}

double WriterStatus::rate(uint64_t measurements) {
    const auto now = std::chrono::steady_clock::now();
    written_.emplace_back(now, measurements);
    while (written_.size() > 2 && now - written_.front().first > kRateWindow) written_.pop_front();
    const double seconds = std::chrono::duration<double>(now - written_.front().first).count();
    return seconds > 0.0 ? static_cast<double>(measurements - written_.front().second) / seconds : 0.0;
}

void WriterStatus::publish(bool stopping) {
    const CommitLoopTotals totals = loop_.totals();
    dbwriter_status_t status{};
    status.utime = runtime::wall_utime();
    status.name = name_;
    status.pid = static_cast<int32_t>(getpid());
    status.database = database_;
    status.whiteboard_id = whiteboard_id_;
    status.measurements = static_cast<int64_t>(totals.measurements);
    {
        std::lock_guard lock(mutex_);
        status.rate = rate(totals.measurements);
    }
    status.lost_total = totals.lost;
    status.dropped = static_cast<int64_t>(queue_.dropped());
    status.last_measurement_id = totals.last_measurement_id;
    status.last_task_event_id = totals.last_task_event_id;  // the dispatcher's receipt, if a db_commit_t was lost
    status.last_commit_utime = totals.last_commit_wall_utime;
    status.deleted = static_cast<int64_t>(totals.deleted);
    status.keep_rows = keep_rows_;
    status.keep_seconds = keep_seconds_;
    status.stopping = stopping;
    status.refused = runtime::refusals_message(bus_.refusals().snapshot());
    status.n_refused = static_cast<int32_t>(status.refused.size());
    if (bus_.publish(channel::dbwriter_status, status) != 0) {
        spdlog::warn("could not publish {} on {}", channel::dbwriter_status, bus_.url());
    }
}

void WriterStatus::after_commit() {
    const int64_t lost = loop_.lost_total();
    bool worth_showing;
    {
        std::lock_guard lock(mutex_);
        worth_showing = !committed_ || lost != lost_shown_;
        committed_ = true;
        lost_shown_ = lost;
    }
    if (worth_showing) publish();
}

}  // namespace diddy::dbwriter
