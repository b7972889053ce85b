#include "event_log_writer.hpp"

#include "wall_clock.hpp"

#include <cerrno>
#include <cstring>

namespace diddy::runtime {

EventLogWriter::EventLogWriter(const std::filesystem::path& file) : file_(file) {
    errno = 0;
    log_ = lcm_eventlog_create(file.c_str(), "w");
    if (log_ == nullptr) {
        throw EventLogError("cannot write the event log " + file.string() + ": " +
                            (errno != 0 ? std::strerror(errno) : std::string("LCM refused it")) +
                            "; give a file in a writable directory");
    }
}

EventLogWriter::~EventLogWriter() {
    std::lock_guard lock(mutex_);
    lcm_eventlog_destroy(log_);  // flushes
}

void EventLogWriter::write(const std::string& channel, const void* data, std::size_t size, int64_t utime) {
    lcm_eventlog_event_t event{};
    event.channellen = static_cast<int32_t>(channel.size());
    event.datalen = static_cast<int32_t>(size);
    event.channel = const_cast<char*>(channel.c_str());  // LCM's API is not const; it only reads
    event.data = const_cast<void*>(data);
    std::lock_guard lock(mutex_);
    // Stamped under the lock: the stamps go up in the order the events are written.
    event.timestamp = utime != 0 ? utime : wall_utime();
    event.eventnum = static_cast<int64_t>(written_);
    if (lcm_eventlog_write_event(log_, &event) == 0) {
        ++written_;
    } else {
        ++failures_;
    }
}

uint64_t EventLogWriter::written() const {
    std::lock_guard lock(mutex_);
    return written_;
}

uint64_t EventLogWriter::failures() const {
    std::lock_guard lock(mutex_);
    return failures_;
}

}  // namespace diddy::runtime
