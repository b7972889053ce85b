#pragma once
// An LCM event log file (LCM's own format: lcm-logplayer, lcm-spy through a replay and
// Python's lcm.EventLog read it), written by one writer from any thread: a batch run's
// record of every message its host published, in publish order. Each event is stamped with
// the wall time it was handed over (as lcm-logger stamps what it hears), so a replay paces the
// messages as the run made them.
//
// write() only copies the event into a buffer; a thread of the writer's own appends the buffer
// to the file, at the latest kWriteEvery after it was handed over (or once kBatchBytes wait).
// The file's writes (ext4 allocating page after page) then cost the run's thread nothing: in a
// batch run they were 40 % of a step. A full buffer (kMaxWaitingBytes) makes write() wait for
// room: nothing is dropped.

#include <lcm/eventlog.h>

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

namespace diddy::runtime {

class EventLogError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class EventLogWriter {
public:
    static constexpr std::chrono::milliseconds kWriteEvery{10};
    static constexpr std::size_t kBatchBytes = 256 * 1024;
    static constexpr std::size_t kMaxWaitingBytes = 64 * 1024 * 1024;

    // Creates (or truncates) the file; throws EventLogError naming it and the fix.
    explicit EventLogWriter(const std::filesystem::path& file);
    ~EventLogWriter();  // writes what waits, then closes
    EventLogWriter(const EventLogWriter&) = delete;
    EventLogWriter& operator=(const EventLogWriter&) = delete;

    const std::filesystem::path& file() const { return file_; }

    // Hands one event over; utime 0 = now (wall time). A failed write is counted, not thrown:
    // the run goes on, and its end says how many were lost.
    void write(const std::string& channel, const void* data, std::size_t size, int64_t utime = 0);
    // Returns once every event handed over before it is in the file (LCM's own stdio buffer aside).
    void flush();
    // What the file holds: they flush() first.
    uint64_t written();
    uint64_t failures();

private:
    void run();  // the writer's thread
    // Appends the events of `batch` (write()'s records) to the file; returns how many failed.
    uint64_t append(const std::string& batch, uint64_t& events);

    std::filesystem::path file_;
    lcm_eventlog_t* log_ = nullptr;  // the writer's thread's alone, but for the constructor and destructor
    std::mutex mutex_;
    std::condition_variable work_;     // the writer's thread waits on it
    std::condition_variable progress_; // a batch went to the file: room, and flush()
    std::string waiting_;              // records: channel length, data length, utime, channel, data
    uint64_t handed_over_ = 0;         // events, ever
    uint64_t done_ = 0;                // of those, written or failed
    uint64_t written_ = 0;
    uint64_t failures_ = 0;
    int flushing_ = 0;                 // flush() calls waiting
    bool stopping_ = false;
    std::thread thread_;
};

}  // namespace diddy::runtime
