#pragma once
// Between the bus thread and the writer thread: the bus thread only decodes and pushes,
// so it never waits for the disk. Bounded in items and in their bytes: when the writer falls
// that far behind, new items are dropped (a measurement shows up as a seq gap, i.e. as loss; a
// task event is sent again by its dispatcher until a commit says it is stored).
// Measurements and task events share the queue so that they share the transactions, in the
// order they came.

#include <diddy/measurement_t.hpp>
#include <diddy/task_event_t.hpp>

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <mutex>
#include <variant>
#include <vector>

namespace diddy::dbwriter {

using Ingested = std::variant<measurement_t, task_event_t>;

class IngestQueue {
public:
    explicit IngestQueue(std::size_t capacity = 200000, std::size_t byte_capacity = 256 * 1024 * 1024)
        : capacity_(capacity), byte_capacity_(byte_capacity) {}

    // False when full or closed (the item is dropped).
    bool push(Ingested item) {
        const std::size_t size = bytes_of(item);
        {
            std::lock_guard lock(mutex_);
            if (closed_ || queue_.size() >= capacity_ || bytes_ + size > byte_capacity_) {
                if (std::holds_alternative<measurement_t>(item)) {
                    ++dropped_;
                } else {
                    ++dropped_task_events_;
                }
                return false;
            }
            bytes_ += size;
            queue_.push_back(std::move(item));
        }
        ready_.notify_one();
        return true;
    }

    // Moves up to `limit` items into `out`, waiting until `deadline` for the first.
    // Returns false once the queue is closed and empty.
    bool pop_until(std::vector<Ingested>& out, std::size_t limit, std::chrono::steady_clock::time_point deadline) {
        std::unique_lock lock(mutex_);
        ready_.wait_until(lock, deadline, [&] { return closed_ || !queue_.empty(); });
        take(out, limit);
        return !(closed_ && queue_.empty()) || !out.empty();
    }

    // Moves up to `limit` items into `out` without waiting.
    void pop_now(std::vector<Ingested>& out, std::size_t limit) {
        std::lock_guard lock(mutex_);
        take(out, limit);
    }

    // Sleeps until `deadline` or until close(); true when closed.
    bool wait_closed_until(std::chrono::steady_clock::time_point deadline) {
        std::unique_lock lock(mutex_);
        return ready_.wait_until(lock, deadline, [&] { return closed_; });
    }

    // No more pushes; what is queued can still be popped.
    void close() {
        {
            std::lock_guard lock(mutex_);
            closed_ = true;
        }
        ready_.notify_all();
    }

    bool empty() const {
        std::lock_guard lock(mutex_);
        return queue_.empty();
    }

    bool closed_and_empty() const {
        std::lock_guard lock(mutex_);
        return closed_ && queue_.empty();
    }

    // Measurements only: what dbwriter_status_t.dropped reports.
    uint64_t dropped() const {
        std::lock_guard lock(mutex_);
        return dropped_;
    }

    uint64_t dropped_task_events() const {
        std::lock_guard lock(mutex_);
        return dropped_task_events_;
    }

private:
    // What an item holds in memory, about.
    static std::size_t bytes_of(const measurement_t& measurement) {
        std::size_t size = sizeof(measurement_t) + measurement.sensor.size();
        for (const auto& load : measurement.loads) size += sizeof(load) + load.description.size();
        return size;
    }
    static std::size_t bytes_of(const task_event_t& event) {
        return sizeof(task_event_t) + event.dispatcher.size() + event.event.size() + event.state.size() +
               event.robot.size() + event.detail.size() + event.pickup.size() + event.dropoff.size();
    }
    static std::size_t bytes_of(const Ingested& item) {
        return std::visit([](const auto& held) { return bytes_of(held); }, item);
    }

    void take(std::vector<Ingested>& out, std::size_t limit) {
        while (!queue_.empty() && out.size() < limit) {
            bytes_ -= bytes_of(queue_.front());
            out.push_back(std::move(queue_.front()));
            queue_.pop_front();
        }
    }

    mutable std::mutex mutex_;
    std::condition_variable ready_;
    std::deque<Ingested> queue_;
    std::size_t capacity_;
    std::size_t byte_capacity_;
    std::size_t bytes_ = 0;
    bool closed_ = false;
    uint64_t dropped_ = 0;
    uint64_t dropped_task_events_ = 0;
};

}  // namespace diddy::dbwriter
