#pragma once
// A message waiting in a component's queue: a copy of its bytes, in one allocation with this
// header, and what every message of its subscription shares (the channel, the component's
// handler, the count of its queued bytes), held once per subscription, not copied per message.
// The bytes count in the queue's byte limit from copy() until the message goes (its handler
// has run, or it was dropped). The executor's queue holds it beside its token
// (Executor::post(QueuedMessage::Ptr, token)), so a message costs no task of its own.

#include <diddy/context.hpp>

#include <atomic>
#include <cstddef>
#include <cstring>
#include <memory>
#include <new>
#include <string>
#include <utility>

namespace diddy::host {

class QueuedMessage {
public:
    // One per subscribe(): its messages keep it alive (a wedged component's queue may outlive
    // the subscription), so none of them copies it.
    struct Subscription {
        std::string channel;
        Context::RawHandler handler;
        std::shared_ptr<std::atomic<std::size_t>> queued_bytes;  // the component's, over all its subscriptions
    };

    struct Free {
        void operator()(QueuedMessage* message) const {
            message->~QueuedMessage();
            ::operator delete(static_cast<void*>(message));
        }
    };
    using Ptr = std::unique_ptr<QueuedMessage, Free>;

    // A copy of size bytes at data, for subscription's handler.
    static Ptr copy(std::shared_ptr<const Subscription> subscription, const void* data, std::size_t size) {
        void* memory = ::operator new(sizeof(QueuedMessage) + size);
        Ptr message(new (memory) QueuedMessage(std::move(subscription), size));
        if (size != 0) std::memcpy(message->bytes(), data, size);
        return message;
    }

    QueuedMessage(const QueuedMessage&) = delete;
    QueuedMessage& operator=(const QueuedMessage&) = delete;

    // Calls the subscription's handler with the copy (on the component's thread).
    void deliver() const { subscription_->handler(RawMessage{subscription_->channel, bytes(), size_}); }

    const std::string& channel() const { return subscription_->channel; }
    const char* data() const { return bytes(); }
    std::size_t size() const { return size_; }

private:
    QueuedMessage(std::shared_ptr<const Subscription> subscription, std::size_t size)
        : subscription_(std::move(subscription)), size_(size) {
        subscription_->queued_bytes->fetch_add(size_, std::memory_order_relaxed);
    }
    ~QueuedMessage() { subscription_->queued_bytes->fetch_sub(size_, std::memory_order_relaxed); }

    // The bytes follow the header in the same allocation.
    char* bytes() { return reinterpret_cast<char*>(this + 1); }
    const char* bytes() const { return reinterpret_cast<const char*>(this + 1); }

    const std::shared_ptr<const Subscription> subscription_;
    const std::size_t size_;
};

}  // namespace diddy::host
