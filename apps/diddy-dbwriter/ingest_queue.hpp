#pragma once
// Between the bus thread and the writer thread: the bus thread only decodes and pushes,
// so it never waits for the disk. Bounded in measurements and in their bytes: when the writer
// falls that far behind, new measurements are dropped (and show up as seq gaps, i.e. as loss).

#include <diddy/measurement_t.hpp>

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <mutex>
#include <vector>

namespace diddy::dbwriter {

class IngestQueue {
public:
    explicit IngestQueue(std::size_t capacity = 200000, std::size_t byte_capacity = 256 * 1024 * 1024)
        : capacity_(capacity), byte_capacity_(byte_capacity) {}

    // False when full or closed (the measurement is dropped).
    bool push(measurement_t measurement) {
        const std::size_t size = bytes_of(measurement);
        {
            std::lock_guard lock(mutex_);
            if (closed_ || queue_.size() >= capacity_ || bytes_ + size > byte_capacity_) {
                ++dropped_;
                return false;
            }
            bytes_ += size;
            queue_.push_back(std::move(measurement));
        }
        ready_.notify_one();
        return true;
    }

    // Moves up to `limit` measurements into `out`, waiting until `deadline` for the first.
    // Returns false once the queue is closed and empty.
    bool pop_until(std::vector<measurement_t>& out, std::size_t limit, std::chrono::steady_clock::time_point deadline) {
        std::unique_lock lock(mutex_);
        ready_.wait_until(lock, deadline, [&] { return closed_ || !queue_.empty(); });
        take(out, limit);
        return !(closed_ && queue_.empty()) || !out.empty();
    }

    // Moves up to `limit` measurements into `out` without waiting.
    void pop_now(std::vector<measurement_t>& out, std::size_t limit) {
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

    uint64_t dropped() const {
        std::lock_guard lock(mutex_);
        return dropped_;
    }

private:
    // What a measurement holds in memory, about.
    static std::size_t bytes_of(const measurement_t& measurement) {
        std::size_t size = sizeof(measurement_t) + measurement.sensor.size();
        for (const auto& load : measurement.loads) size += sizeof(load) + load.description.size();
        return size;
    }

    void take(std::vector<measurement_t>& out, std::size_t limit) {
        while (!queue_.empty() && out.size() < limit) {
            bytes_ -= bytes_of(queue_.front());
            out.push_back(std::move(queue_.front()));
            queue_.pop_front();
        }
    }

    mutable std::mutex mutex_;
    std::condition_variable ready_;
    std::deque<measurement_t> queue_;
    std::size_t capacity_;
    std::size_t byte_capacity_;
    std::size_t bytes_ = 0;
    bool closed_ = false;
    uint64_t dropped_ = 0;
};

}  // namespace diddy::dbwriter
