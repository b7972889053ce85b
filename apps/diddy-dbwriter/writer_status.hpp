#pragma once
// diddy-dbwriter in `diddy-ctl list`: its dbwriter_status_t on DIDDY_DBWRITER_STATUS, at
// 1 Hz, when a list request asks every host, when something a user watches changes (the
// first commit, a new loss), and once more as it exits.

#include "bus.hpp"
#include "commit_loop.hpp"
#include "ingest_queue.hpp"

#include <chrono>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <utility>

namespace diddy::dbwriter {

class WriterStatus {
public:
    WriterStatus(runtime::Bus& bus, const CommitLoop& loop, const IngestQueue& queue, const WhiteboardWriter& writer,
                 const CommitLoopSettings& settings);

    // Publishes the status now; any thread.
    void publish(bool stopping = false);
    // After a commit: publishes when the first commit or a new loss should be seen at once.
    void after_commit();

private:
    double rate(uint64_t measurements);  // per second over the last few seconds

    runtime::Bus& bus_;
    const CommitLoop& loop_;
    const IngestQueue& queue_;
    std::string name_;
    std::string database_;
    std::string whiteboard_id_;
    int64_t keep_rows_;
    int64_t keep_seconds_;
    std::mutex mutex_;
    std::deque<std::pair<std::chrono::steady_clock::time_point, uint64_t>> written_;  // samples for the rate
    bool committed_ = false;
    int64_t lost_shown_ = 0;
};

}  // namespace diddy::dbwriter
