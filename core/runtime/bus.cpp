#include "bus.hpp"

#include <diddy/robot_name.hpp>

#include "lcm_url.hpp"

#include <cstdio>
#include <unistd.h>
#include <regex>
#include <string_view>

namespace diddy::runtime {

namespace {

// The family of a channel: its part before the first '/' ("DIDDY_MEASUREMENT" of
// "DIDDY_MEASUREMENT/r1").
// A view: the wire sender asks lcm_delivers() for every message it sends.
std::string_view family_of(std::string_view channel) { return channel.substr(0, channel.find('/')); }

// LCM subscribes by regular expression (anchored at both ends); we want exactly the family:
// FAMILY and FAMILY/anything, not FAMILY_STATUS.
std::string family_pattern(const std::string& family) {
    static const std::regex special(R"([.^$|()\[\]{}*+?\\])");
    return std::regex_replace(family, special, R"(\$&)") + "(/.*)?";
}

}  // namespace

namespace {

// lcm_create explains a failure in a paragraph on stderr that names tools Debian 12 lacks
// (ifconfig, route). Hold that back, so the caller can say it in one line with the fix.
lcm_t* create_lcm_quietly(const std::string& url, std::string& held_back) {
    std::fflush(stderr);
    FILE* capture = std::tmpfile();
    const int saved_stderr = capture != nullptr ? dup(STDERR_FILENO) : -1;
    if (saved_stderr >= 0) dup2(fileno(capture), STDERR_FILENO);
    lcm_t* lcm = lcm_create(url.c_str());
    if (saved_stderr >= 0) {
        std::fflush(stderr);
        dup2(saved_stderr, STDERR_FILENO);
        close(saved_stderr);
        std::rewind(capture);
        char buffer[4096];
        std::size_t length;
        while ((length = std::fread(buffer, 1, sizeof buffer, capture)) > 0) held_back.append(buffer, length);
    }
    if (capture != nullptr) std::fclose(capture);
    return lcm;
}

}  // namespace

Bus::Bus(const std::string& url, int queue_capacity)
    : url_(url.empty() ? default_lcm_url() : url), queue_capacity_(queue_capacity) {
    std::string lcm_said;
    lcm_ = create_lcm_quietly(url_, lcm_said);
    if (lcm_ != nullptr && !lcm_said.empty()) {
        std::fputs(lcm_said.c_str(), stderr);  // not an error: pass it on as LCM said it
    }
    if (lcm_ == nullptr) {
        if (url_.rfind("udpm://", 0) == 0) {
            throw BusError("cannot open LCM at " + url_ +
                           ": no multicast route (or a bad address). On a machine with no network: "
                           "ip link set lo multicast on; ip route add 224.0.0.0/4 dev lo");
        }
        throw BusError("cannot open LCM at " + url_ +
                       ": bad LCM URL; use udpm://GROUP:PORT?ttl=0 (multicast) or memq:// (in-process)");
    }
}

Bus::~Bus() {
    stop();
    wire_.reset();  // sends what is still queued
    lcm_destroy(lcm_);
}

void Bus::set_in_host_delivery(bool on) {
    if (on && !wire_) {
        wire_ = std::make_unique<WireSender>(
            lcm_,
            [](const std::string& channel, uint64_t failures) {
                // Counted by the sender (wire_failures()); here only logged.
                if (worth_logging(failures)) {
                    spdlog::warn("publishing on {} failed ({} failures so far)", channel, failures);
                }
            },
            [this](const std::string& channel, const std::string& bytes) {
                // Noted just before it is sent, on the sender's thread: its copy cannot come
                // back first, and the echo window counts from the send, not from publish();
                // behind a burst of 10,000 queued messages on a slow machine the two are
                // seconds apart. Only a channel that LCM delivers to us comes back at all.
                if (lcm_delivers(channel)) echoes_.sent(channel, bytes.data(), bytes.size());
            });
    }
    in_host_delivery_.store(on && wire_ != nullptr, std::memory_order_release);
}

void Bus::keep_in_host(Recorder record) {
    record_ = std::move(record);
    kept_in_host_.store(true, std::memory_order_release);
}

int Bus::publish(const std::string& channel, const void* data, std::size_t size) {
    if (kept_in_host()) {
        // Recorded before any subscriber sees it: what a handler publishes in reaction is
        // then written after its cause, as on the wire.
        if (record_) record_(channel, data, size);
        dispatch(channel, data, size);
        return 0;
    }
    if (!in_host_delivery()) {
        return lcm_publish(lcm_, channel.c_str(), data, static_cast<unsigned>(size));
    }
    // Its echo is noted by the wire sender, just before it sends it (set_in_host_delivery).
    // Its place on the wire is taken before any subscriber here sees it: what a handler
    // publishes in reaction (at once, or from another thread) then goes out after its cause.
    // The sender's thread is woken only after the subscribers here: on 2 cores, waking it
    // first made the in-host hop wait behind its sendto.
    const bool wake = wire_->queue(channel, data, size);
    dispatch(channel, data, size);
    if (wake) wire_->wake();
    return 0;
}

bool Bus::lcm_delivers(const std::string& channel) {
    std::lock_guard lock(lcm_channels_mutex_);
    return lcm_channels_.find(family_of(channel)) != lcm_channels_.end();
}

void Bus::lcm_subscribe_family_of(const std::string& channel) {
    // One LCM subscription per family, kept for the host's life: dispatch() finds the handlers.
    // Under neither of our locks: LCM holds its own while it calls dispatch(), whose handlers
    // may publish, and publish() asks lcm_delivers().
    const std::string family(family_of(channel));
    bool first = false;
    {
        std::lock_guard lock(lcm_channels_mutex_);
        first = lcm_channels_.insert(family).second;
    }
    if (first) {
        lcm_subscription_t* subscription =
            lcm_subscribe(lcm_, family_pattern(family).c_str(), &Bus::on_lcm_message, this);
        lcm_subscription_set_queue_capacity(subscription, queue_capacity_);
    }
}

Bus::SubscriptionId Bus::add_handler(HandlerTable& table, std::map<SubscriptionId, std::string>& key_of,
                                     const std::string& key, Handler handler) {
    SubscriptionId id = 0;
    {
        std::lock_guard lock(dispatch_mutex_);
        id = next_id_++;
        table[key].emplace(id, std::move(handler));
        key_of.emplace(id, key);
    }
    lcm_subscribe_family_of(key);
    return id;
}

Bus::SubscriptionId Bus::subscribe(const std::string& channel, Handler handler) {
    return add_handler(handlers_, channel_of_, channel, std::move(handler));
}

Bus::SubscriptionId Bus::subscribe_family(const std::string& base, Handler handler) {
    return add_handler(families_, family_of_, base, std::move(handler));
}

void Bus::unsubscribe(SubscriptionId id) {
    std::lock_guard lock(dispatch_mutex_);
    for (auto [table, key_of] : {std::pair{&handlers_, &channel_of_}, std::pair{&families_, &family_of_}}) {
        const auto key = key_of->find(id);
        if (key == key_of->end()) continue;
        const auto handlers = table->find(key->second);
        handlers->second.erase(id);
        if (handlers->second.empty()) table->erase(handlers);
        key_of->erase(key);
        return;
    }
}

void Bus::count_malformed(const std::string& channel, std::size_t size, const std::string& why) {
    log_malformed(refusals_, *spdlog::default_logger(), channel, size, why);
}

void Bus::count_implausible(const std::string& channel, const std::string& why) {
    log_implausible(refusals_, *spdlog::default_logger(), channel, why);
}

void Bus::on_lcm_message(const lcm_recv_buf_t* buffer, const char* channel, void* self) {
    Bus& bus = *static_cast<Bus*>(self);
    const std::string name(channel);
    if (bus.kept_in_host()) return;  // nothing of ours went out; nothing from outside comes in
    if (bus.in_host_delivery() && bus.echoes_.is_echo(name, buffer->data, buffer->data_size)) {
        return;  // delivered in this process when it was published
    }
    bus.dispatch(name, buffer->data, buffer->data_size);
}

void Bus::dispatch(const std::string& channel, const void* data, std::size_t size) {
    std::lock_guard lock(dispatch_mutex_);
    // By pointer, not iterator: a handler's subscribe() may rehash the tables, which moves no node.
    std::map<SubscriptionId, Handler>* exact = nullptr;
    if (const auto found = handlers_.find(channel); found != handlers_.end()) exact = &found->second;
    std::map<SubscriptionId, Handler>* family = nullptr;
    if (!families_.empty()) {
        const std::string base(family_of(channel));
        const auto found = families_.find(base);
        // A family's handlers get the base and its robots' channels, not BASE/anything.
        if (found != families_.end() && channel::robot_of(channel, base)) family = &found->second;
    }
    if (exact == nullptr && family == nullptr) return;  // another robot's, say: not ours to judge
    if (size > kMaxMessageBytes) {
        count_malformed(channel, size, "larger than the " + std::to_string(kMaxMessageBytes / 1024) +
                                           " KiB a diddy message may be");
        return;
    }
    if (exact != nullptr) {
        for (auto& [id, handler] : *exact) handler(channel, data, size);
    }
    if (family != nullptr) {
        for (auto& [id, handler] : *family) handler(channel, data, size);
    }
}

void Bus::start() {
    // Kept in the host, nothing comes in from LCM: no thread to read it (and none to wait
    // for at stop(), up to the receive loop's 100 ms).
    if (kept_in_host() || receiving_.exchange(true)) {
        return;
    }
    receive_thread_ = std::thread([this] { receive_loop(); });
}

void Bus::stop() {
    if (!receiving_.exchange(false)) {
        return;
    }
    receive_thread_.join();
}

void Bus::receive_loop() {
    while (receiving_.load()) {
        lcm_handle_timeout(lcm_, 100);  // wakes every 100 ms to notice stop()
    }
}

}  // namespace diddy::runtime
