#pragma once
// Replies that an HTTP thread waits for while the bus handler delivers them: the panel sends
// a request with an id of its own and blocks that one browser's request (never a bus handler)
// until the first reply with that id, or the timeout.

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <optional>

namespace diddy::panel {

template <class Reply>
class PendingReplies {
public:
    // Before sending: a reply that comes before wait() is kept.
    void expect(int64_t id) {
        std::lock_guard lock(mutex_);
        pending_[id];
    }
    // The first reply with an expected id; others (another requester's, a second answer) are ignored.
    void deliver(int64_t id, const Reply& reply) {
        {
            std::lock_guard lock(mutex_);
            const auto found = pending_.find(id);
            if (found == pending_.end() || found->second) return;
            found->second = reply;
        }
        changed_.notify_all();
    }
    // The reply, or nullopt after `timeout` or once abandon_all() was called. Forgets the id.
    std::optional<Reply> wait(int64_t id, std::chrono::milliseconds timeout) {
        return wait(id, timeout, timeout, [] {});
    }
    // The same, calling `resend` every `resend_every` until then: a request lost on a busy bus
    // (UDP drops what a full receive buffer cannot hold) goes again with the same id, as
    // diddy-ctl's do, and its receiver answers a resend as it answered the first.
    std::optional<Reply> wait(int64_t id, std::chrono::milliseconds timeout, std::chrono::milliseconds resend_every,
                              const std::function<void()>& resend) {
        const auto deadline = std::chrono::steady_clock::now() + timeout;
        std::unique_lock lock(mutex_);
        while (!abandoned_ && !pending_[id].has_value()) {
            const auto now = std::chrono::steady_clock::now();
            if (now >= deadline) break;
            if (changed_.wait_until(lock, std::min(deadline, now + resend_every),
                                    [&] { return abandoned_ || pending_[id].has_value(); })) {
                break;
            }
            if (std::chrono::steady_clock::now() >= deadline) break;
            lock.unlock();
            resend();
            lock.lock();
        }
        std::optional<Reply> reply = pending_[id];
        pending_.erase(id);
        return reply;
    }
    // The panel stops: every waiter returns now.
    void abandon_all() {
        {
            std::lock_guard lock(mutex_);
            abandoned_ = true;
        }
        changed_.notify_all();
    }

private:
    std::mutex mutex_;
    std::condition_variable changed_;
    std::map<int64_t, std::optional<Reply>> pending_;
    bool abandoned_ = false;
};

}  // namespace diddy::panel
