#pragma once
// An LCM event log file (LCM's own format: lcm-logplayer, lcm-spy through a replay and
// Python's lcm.EventLog read it), written by one writer from any thread: a batch run's
// record of every message its host published, in publish order. Each event is stamped with
// the wall time it was written (as lcm-logger stamps what it hears), so a replay paces the
// messages as the run made them.

#include <lcm/eventlog.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <string>

namespace diddy::runtime {

class EventLogError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class EventLogWriter {
public:
    // Creates (or truncates) the file; throws EventLogError naming it and the fix.
    explicit EventLogWriter(const std::filesystem::path& file);
    ~EventLogWriter();  // flushes and closes
    EventLogWriter(const EventLogWriter&) = delete;
    EventLogWriter& operator=(const EventLogWriter&) = delete;

    const std::filesystem::path& file() const { return file_; }

    // Appends one event; utime 0 = now (wall time). A failed write is counted, not thrown:
    // the run goes on, and its end says how many were lost.
    void write(const std::string& channel, const void* data, std::size_t size, int64_t utime = 0);
    uint64_t written() const;
    uint64_t failures() const;

private:
    std::filesystem::path file_;
    mutable std::mutex mutex_;  // one writer: events go in the order their publish() took it
    lcm_eventlog_t* log_ = nullptr;
    uint64_t written_ = 0;
    uint64_t failures_ = 0;
};

}  // namespace diddy::runtime
