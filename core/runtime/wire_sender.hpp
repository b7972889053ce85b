#pragma once
// Sends a Bus's messages on LCM from a thread of its own, in the order they were handed over.
//
// With in-host delivery the publishing thread hands the message to its host's subscribers
// itself; the wire copy (for every other process) need not hold it up: `sendto` of a multicast
// datagram costs about as much again on a small VM. The order is the order of send(): a
// message a handler publishes in reaction is handed over after the message it reacts to, so
// no other process ever sees an effect before its cause. At most kMaxQueued messages (or
// kMaxQueuedBytes) wait; beyond that send() waits for room, so nothing is dropped. The
// destructor sends what is still queued. Just before each lcm_publish it calls the sending
// handler (the Bus notes its echo there: the copy cannot come back before it is sent, and a
// message that waited long in the queue is still noted when it leaves).

#include <lcm/lcm.h>

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

namespace diddy::runtime {

class WireSender {
public:
    static constexpr std::size_t kMaxQueued = 10000;
    static constexpr std::size_t kMaxQueuedBytes = 64 * 1024 * 1024;
    // Called on the sender's thread when LCM refuses a message, with its channel and the count so far.
    using FailureHandler = std::function<void(const std::string& channel, uint64_t failures)>;
    // Called on the sender's thread just before a message goes to LCM, in the order of queue().
    using SendingHandler = std::function<void(const std::string& channel, const std::string& bytes)>;

    WireSender(lcm_t* lcm, FailureHandler on_failure, SendingHandler on_sending = nullptr);
    ~WireSender();
    WireSender(const WireSender&) = delete;
    WireSender& operator=(const WireSender&) = delete;

    // Queues the message in its place on the wire. Returns true when the sender's thread must
    // be woken (wake()): the caller may first do what is more urgent (the in-host delivery),
    // because the place is taken already.
    [[nodiscard]] bool queue(const std::string& channel, const void* data, std::size_t size);
    void wake();

    // Messages LCM refused so far: the one count of them (Bus::wire_failures() reads it).
    uint64_t failures() const { return failures_.load(std::memory_order_relaxed); }

private:
    struct Outgoing {
        std::string channel;
        std::string bytes;
    };
    void run();

    lcm_t* const lcm_;
    const FailureHandler on_failure_;
    const SendingHandler on_sending_;
    std::mutex mutex_;
    std::condition_variable changed_;  // something queued, room made, or stopping
    std::deque<Outgoing> queue_;
    std::size_t queued_bytes_ = 0;
    bool sending_ = false;  // the thread holds a message it took from the queue
    bool stopping_ = false;
    std::atomic<uint64_t> failures_{0};
    std::thread thread_;
};

}  // namespace diddy::runtime
