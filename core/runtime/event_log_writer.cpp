#include "event_log_writer.hpp"

#include "wall_clock.hpp"

#include <cerrno>
#include <cstring>

namespace diddy::runtime {

namespace {

struct RecordHeader {
    uint32_t channel_size;
    uint32_t data_size;
    int64_t utime;
};

}  // namespace

EventLogWriter::EventLogWriter(const std::filesystem::path& file) : file_(file) {
    errno = 0;
    log_ = lcm_eventlog_create(file.c_str(), "w");
    if (log_ == nullptr) {
        throw EventLogError("cannot write the event log " + file.string() + ": " +
                            (errno != 0 ? std::strerror(errno) : std::string("LCM refused it")) +
                            "; give a file in a writable directory");
    }
    thread_ = std::thread([this] { run(); });
}

EventLogWriter::~EventLogWriter() {
    {
        std::lock_guard lock(mutex_);
        stopping_ = true;
    }
    work_.notify_all();
    thread_.join();  // it writes what waits first
    lcm_eventlog_destroy(log_);  // flushes
}

void EventLogWriter::write(const std::string& channel, const void* data, std::size_t size, int64_t utime) {
    std::unique_lock lock(mutex_);
    progress_.wait(lock, [&] { return waiting_.size() < kMaxWaitingBytes || stopping_; });
    // Stamped under the lock: the stamps go up in the order the events are written.
    const RecordHeader header{static_cast<uint32_t>(channel.size()), static_cast<uint32_t>(size),
                              utime != 0 ? utime : wall_utime()};
    waiting_.append(reinterpret_cast<const char*>(&header), sizeof header);
    waiting_.append(channel);
    waiting_.append(static_cast<const char*>(data), size);
    ++handed_over_;
    const bool full = waiting_.size() >= kBatchBytes;
    lock.unlock();
    if (full) work_.notify_one();
}

void EventLogWriter::flush() {
    std::unique_lock lock(mutex_);
    const uint64_t until = handed_over_;
    ++flushing_;
    work_.notify_one();
    progress_.wait(lock, [&] { return done_ >= until; });
    --flushing_;
}

uint64_t EventLogWriter::written() {
    flush();
    std::lock_guard lock(mutex_);
    return written_;
}

uint64_t EventLogWriter::failures() {
    flush();
    std::lock_guard lock(mutex_);
    return failures_;
}

void EventLogWriter::run() {
    std::string batch;
    std::unique_lock lock(mutex_);
    for (;;) {
        // Nothing waiting: sleep (a true predicate would not let go of the lock, and a flush()
        // waiting for it could never see its events done).
        work_.wait_for(lock, kWriteEvery, [&] {
            return stopping_ || (!waiting_.empty() && (flushing_ > 0 || waiting_.size() >= kBatchBytes));
        });
        if (waiting_.empty()) {
            if (stopping_) return;
            continue;
        }
        batch.clear();
        batch.swap(waiting_);  // the run's threads go on filling the other buffer meanwhile
        lock.unlock();
        uint64_t events = 0;
        const uint64_t failed = append(batch, events);
        lock.lock();
        done_ += events;
        written_ += events - failed;
        failures_ += failed;
        progress_.notify_all();
    }
}

uint64_t EventLogWriter::append(const std::string& batch, uint64_t& events) {
    uint64_t failed = 0;
    for (std::size_t at = 0; at < batch.size(); ++events) {
        RecordHeader header;
        std::memcpy(&header, batch.data() + at, sizeof header);
        at += sizeof header;
        lcm_eventlog_event_t event{};
        event.channellen = static_cast<int32_t>(header.channel_size);
        event.datalen = static_cast<int32_t>(header.data_size);
        // LCM's API is not const; it only reads, channellen bytes of the channel (no NUL).
        event.channel = const_cast<char*>(batch.data() + at);
        at += header.channel_size;
        event.data = const_cast<char*>(batch.data() + at);
        at += header.data_size;
        event.timestamp = header.utime;
        event.eventnum = static_cast<int64_t>(written_ + events - failed);
        if (lcm_eventlog_write_event(log_, &event) != 0) ++failed;
    }
    return failed;
}

}  // namespace diddy::runtime
