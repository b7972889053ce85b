#pragma once
// A message waiting in a component's queue: its channel and a copy of its bytes, in one
// allocation (make_shared), with the bytes' share of the queue's byte limit, taken when it is
// made and given back when it goes (its handler has run, or it was dropped).

#include <atomic>
#include <cstddef>
#include <memory>
#include <string>

namespace diddy::host {

struct QueuedMessage {
    QueuedMessage(const std::string& from, const void* data, std::size_t size,
                  std::shared_ptr<std::atomic<std::size_t>> queued_bytes)
        : channel(from), bytes(static_cast<const char*>(data), size), queued(std::move(queued_bytes)) {
        queued->fetch_add(size, std::memory_order_relaxed);
    }
    ~QueuedMessage() { queued->fetch_sub(bytes.size(), std::memory_order_relaxed); }
    QueuedMessage(const QueuedMessage&) = delete;
    QueuedMessage& operator=(const QueuedMessage&) = delete;

    const std::string channel;
    const std::string bytes;
    const std::shared_ptr<std::atomic<std::size_t>> queued;
};

}  // namespace diddy::host
