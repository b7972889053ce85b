#include "wire_sender.hpp"

namespace diddy::runtime {

WireSender::WireSender(lcm_t* lcm, FailureHandler on_failure, SendingHandler on_sending)
    : lcm_(lcm), on_failure_(std::move(on_failure)), on_sending_(std::move(on_sending)), thread_([this] { run(); }) {}

WireSender::~WireSender() {
    {
        std::lock_guard lock(mutex_);
        stopping_ = true;
    }
    changed_.notify_all();
    thread_.join();  // run() sends what is queued before it ends
}

bool WireSender::queue(const std::string& channel, const void* data, std::size_t size) {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] {
        return queue_.empty() || (queue_.size() < kMaxQueued && queued_bytes_ + size <= kMaxQueuedBytes);
    });
    queue_.push_back({channel, std::string(static_cast<const char*>(data), size)});
    queued_bytes_ += size;
    return queue_.size() == 1 && !sending_;  // else the thread is busy and will find it
}

void WireSender::wake() { changed_.notify_all(); }

void WireSender::run() {
    std::unique_lock lock(mutex_);
    while (true) {
        changed_.wait(lock, [&] { return !queue_.empty() || stopping_; });
        if (queue_.empty()) return;  // stopping, and everything is sent
        Outgoing message = std::move(queue_.front());
        queue_.pop_front();
        queued_bytes_ -= message.bytes.size();
        sending_ = true;
        lock.unlock();
        changed_.notify_all();  // room for a waiting send()
        if (on_sending_) on_sending_(message.channel, message.bytes);
        const int result =
            lcm_publish(lcm_, message.channel.c_str(), message.bytes.data(), static_cast<unsigned>(message.bytes.size()));
        if (result != 0) {
            const uint64_t failures = failures_.fetch_add(1, std::memory_order_relaxed) + 1;
            if (on_failure_) on_failure_(message.channel, failures);
        }
        lock.lock();
        sending_ = false;
    }
}

}  // namespace diddy::runtime
