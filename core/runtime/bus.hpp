#pragma once
// The one LCM connection of a diddy program: a receive thread, and a dispatch table from
// channel to the handlers that want it. diddy-host, diddy-dbwriter, diddy-ctl, diddy-trace
// and the benchmarks all talk to the bus through it.
//
// Handlers run on the receive thread and must be quick: the host's only queue the bytes
// onto a component's executor. subscribe<Message>() checks every message before LCM
// decodes it (diddy/wire_check.hpp) and counts what it refuses, per channel.

#include <lcm/lcm.h>

#include <diddy/encoded.hpp>
#include <diddy/log_throttle.hpp>
#include <diddy/refusals.hpp>
#include <diddy/wire_check.hpp>

#include <spdlog/spdlog.h>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>

namespace diddy::runtime {

class BusError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class Bus {
public:
    using Handler = std::function<void(const std::string& channel, const void* data, std::size_t size)>;
    using SubscriptionId = uint64_t;

    // LCM queues at most this many received messages per channel until they are dispatched
    // (LCM's own default is 30: a few milliseconds of a busy receive thread at kilohertz rates).
    static constexpr int kDefaultQueueCapacity = 10000;
    // No diddy message is larger (a host's status with fifty components is some 50 KiB): a
    // larger one is refused before any handler sees it, so that queues of messages stay small.
    static constexpr std::size_t kMaxMessageBytes = 256 * 1024;

    // Connects to url ("" = default_lcm_url()). Throws BusError with the fix, in one line,
    // when LCM cannot be created (bad URL, no multicast route).
    explicit Bus(const std::string& url, int queue_capacity = kDefaultQueueCapacity);
    ~Bus();
    Bus(const Bus&) = delete;
    Bus& operator=(const Bus&) = delete;

    const std::string& url() const { return url_; }

    // Returns 0 on success, like lcm_publish.
    int publish(const std::string& channel, const void* data, std::size_t size);

    // Encodes an LCM-generated message (diddy/encoded.hpp) and publishes it; -1 when it
    // cannot be encoded.
    template <class Message>
    int publish(const std::string& channel, const Message& message) {
        const std::optional<std::string> bytes = encoded(message);
        return bytes ? publish(channel, bytes->data(), bytes->size()) : -1;
    }

    // The raw bytes of every message on channel. Safe from any thread. After unsubscribe()
    // returns, the handler is not running and will not be called again.
    SubscriptionId subscribe(const std::string& channel, Handler handler);
    void unsubscribe(SubscriptionId id);

    // Every well-formed Message on channel; the rest is counted in refusals() and logged
    // (the first, then every 1000th).
    template <class Message>
    SubscriptionId subscribe(const std::string& channel, std::function<void(const Message&)> handler) {
        return subscribe(channel, [this, handler = std::move(handler)](const std::string& from, const void* data,
                                                                      std::size_t size) {
            Message message;
            std::string why;
            if (!wire::decode(data, size, message, &why)) {
                count_malformed(from, size, why);
                return;
            }
            handler(message);
        });
    }

    // What this program refused on its subscriptions, per channel (shown in its status).
    void count_malformed(const std::string& channel, std::size_t size, const std::string& why);
    void count_implausible(const std::string& channel, const std::string& why);
    Refusals& refusals() { return refusals_; }
    const Refusals& refusals() const { return refusals_; }

    // Starts the receive thread; stop() (and the destructor) ends it.
    void start();
    void stop();

private:
    static void on_lcm_message(const lcm_recv_buf_t* buffer, const char* channel, void* self);
    void dispatch(const std::string& channel, const void* data, std::size_t size);
    void receive_loop();

    std::string url_;
    int queue_capacity_;
    lcm_t* lcm_ = nullptr;

    struct Subscription {
        std::string channel;
        Handler handler;
    };
    std::mutex dispatch_mutex_;  // held while handlers run, so unsubscribe() waits for them
    std::map<SubscriptionId, Subscription> subscriptions_;
    SubscriptionId next_id_ = 1;
    std::mutex lcm_channels_mutex_;
    std::set<std::string> lcm_channels_;  // channels LCM already delivers to us
    Refusals refusals_;

    std::atomic<bool> receiving_{false};
    std::thread receive_thread_;
};

}  // namespace diddy::runtime
