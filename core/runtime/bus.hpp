#pragma once
// The one LCM connection of a diddy program: a receive thread, and a dispatch table from
// channel to the handlers that want it. diddy-host, diddy-dbwriter, diddy-ctl, diddy-trace
// and the benchmarks all talk to the bus through it.
//
// Handlers run on the receive thread and must be quick: the host's only queue the bytes
// onto a component's executor. subscribe<Message>() checks every message before LCM
// decodes it (diddy/wire_check.hpp) and counts what it refuses, per channel.
//
// In-host delivery (a host turns it on; [host] in_host_delivery): publish() hands the
// message to the wire sender (wire_sender.hpp: LCM, for every other process, in order) and
// then to this Bus's own subscribers at once, on the publishing thread; the copy LCM loops
// back is recognised (echo_filter.hpp) and not delivered again. Handlers then also run on publishing threads, one at a time as before.

#include <lcm/lcm.h>

#include <diddy/encoded.hpp>
#include <diddy/log_throttle.hpp>
#include <diddy/refusals.hpp>
#include <diddy/wire_check.hpp>

#include "echo_filter.hpp"
#include "wire_sender.hpp"
#include "work_in_flight.hpp"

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
#include <unordered_map>

namespace diddy::runtime {

class BusError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class Bus {
public:
    using Handler = std::function<void(const std::string& channel, const void* data, std::size_t size)>;
    using SubscriptionId = uint64_t;

    // LCM queues at most this many received messages per channel family (a base and its
    // robots' channels, BASE and BASE/r1: see subscribe_family) until they are dispatched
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

    // Before the first publish(), once: deliver in this process without LCM's round trip
    // (see above). Off by default: diddy-ctl, diddy-dbwriter and the tools need not.
    void set_in_host_delivery(bool on);
    bool in_host_delivery() const { return in_host_delivery_.load(std::memory_order_acquire); }
    // Before start() and the first publish(), once, instead of the above: a batch run's bus.
    // publish() hands each message to `record` (the run's event log) and then to this Bus's
    // own subscribers, and never to LCM: nothing this process publishes leaves it, and
    // nothing is read from LCM.
    using Recorder = std::function<void(const std::string& channel, const void* data, std::size_t size)>;
    void keep_in_host(Recorder record);
    bool kept_in_host() const { return kept_in_host_.load(std::memory_order_acquire); }
    // Copies of our own messages that LCM never looped back (lost on the way): with in-host
    // delivery on, a sign that other processes lose messages too.
    uint64_t unheard_echoes() const { return echoes_.unheard(); }
    // What the host's components' queued messages count in (lockstep waits for it to drain).
    WorkInFlight& work_in_flight() { return work_in_flight_; }
    // Messages LCM refused on the wire sender's thread (in-host delivery on; off, publish()
    // returns the refusal and the caller counts it).
    uint64_t wire_failures() const { return wire_ ? wire_->failures() : 0; }

    // Returns 0 on success, like lcm_publish. With in-host delivery on, this process's
    // subscribers have the message (queued) when it returns, and it is on its way to LCM,
    // after every message published before it (a refusal of LCM's is then logged, counted
    // in wire_failures(), and not returned).
    int publish(const std::string& channel, const void* data, std::size_t size);

    // Encodes an LCM-generated message (diddy/encoded.hpp) and publishes it; -1 when it
    // cannot be encoded.
    template <class Message>
    int publish(const std::string& channel, const Message& message) {
        int result = -1;
        with_encoded(message, [&](const void* data, std::size_t size) { result = publish(channel, data, size); });
        return result;
    }

    // The raw bytes of every message on channel. Safe from any thread. After unsubscribe()
    // returns, the handler is not running and will not be called again.
    SubscriptionId subscribe(const std::string& channel, Handler handler);
    // The raw bytes of every message on `base` and on every robot's channel of it (BASE/r1,
    // BASE/r2: diddy/robot_name.hpp); the handler is given the channel it came on. For whom
    // listens to a whole fleet: the writer, diddy-trace, the panel.
    SubscriptionId subscribe_family(const std::string& base, Handler handler);
    void unsubscribe(SubscriptionId id);

    // Every well-formed Message on channel; the rest is counted in refusals() and logged
    // (the first, then every 1000th).
    template <class Message>
    SubscriptionId subscribe(const std::string& channel, std::function<void(const Message&)> handler) {
        return subscribe(channel, decoding<Message>([handler = std::move(handler)](const std::string&,
                                                                                   const Message& message) {
            handler(message);
        }));
    }

    // Every well-formed Message of the family `base`, with the channel it came on.
    template <class Message>
    SubscriptionId subscribe_family(const std::string& base,
                                    std::function<void(const std::string& channel, const Message&)> handler) {
        return subscribe_family(base, decoding<Message>(std::move(handler)));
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
    using HandlerTable = std::unordered_map<std::string, std::map<SubscriptionId, Handler>>;

    // A handler that checks and decodes each message as Message, counts and logs what it
    // refuses, and hands the rest on with the channel it came on.
    template <class Message, class Then>
    Handler decoding(Then then) {
        return [this, then = std::move(then)](const std::string& from, const void* data, std::size_t size) {
            Message message;
            std::string why;
            if (!wire::decode(data, size, message, &why)) {
                count_malformed(from, size, why);
                return;
            }
            then(from, message);
        };
    }
    SubscriptionId add_handler(HandlerTable& table, std::map<SubscriptionId, std::string>& key_of,
                               const std::string& key, Handler handler);
    static void on_lcm_message(const lcm_recv_buf_t* buffer, const char* channel, void* self);
    void dispatch(const std::string& channel, const void* data, std::size_t size);
    bool lcm_delivers(const std::string& channel);
    void lcm_subscribe_family_of(const std::string& channel);
    void receive_loop();

    std::string url_;
    int queue_capacity_;
    lcm_t* lcm_ = nullptr;

    // Held while handlers run, so unsubscribe() waits for them; recursive, because with
    // in-host delivery a handler that publishes dispatches again on its own thread.
    std::recursive_mutex dispatch_mutex_;
    // Per channel, its handlers in the order they subscribed: a publish looks up one channel,
    // not every subscription, by its hash (a tree compared every channel's common "DIDDY_" at
    // each level). Node-based maps, so that a handler may subscribe while it is called: a new
    // channel may rehash the table, which moves no channel's handlers (dispatch() holds them
    // by reference), and a new handler goes into a std::map, whose iterators stay valid.
    HandlerTable handlers_;
    std::map<SubscriptionId, std::string> channel_of_;
    HandlerTable families_;  // by base
    std::map<SubscriptionId, std::string> family_of_;
    SubscriptionId next_id_ = 1;
    std::mutex lcm_channels_mutex_;
    // LCM subscribes by family (the part of a channel before its first '/'), once each: the
    // families never overlap, so LCM hands each message over once, whoever subscribed to it.
    std::set<std::string, std::less<>> lcm_channels_;  // the families LCM already delivers to us
    Refusals refusals_;
    std::atomic<bool> in_host_delivery_{false};
    Recorder record_;  // set by keep_in_host(), before the flag
    std::atomic<bool> kept_in_host_{false};
    EchoFilter echoes_;
    WorkInFlight work_in_flight_;
    std::unique_ptr<WireSender> wire_;  // made by set_in_host_delivery(true), before the flag

    std::atomic<bool> receiving_{false};
    std::thread receive_thread_;
};

}  // namespace diddy::runtime
