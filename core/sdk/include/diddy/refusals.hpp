#pragma once
// What a receiver refused, per channel: messages that did not decode (malformed) and
// messages that decoded but could not be true (implausible). Hosts, components and
// diddy-dbwriter count here and show it in their status (channel_refusals_t).
// Safe from any thread.

#include "diddy/log_throttle.hpp"

#include <spdlog/logger.h>

#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace diddy {

struct ChannelRefusals {
    std::string channel;
    uint64_t malformed = 0;
    uint64_t implausible = 0;
    std::string last;  // why the last one was refused
};

// `text` made safe to show: at most `limit` bytes, and every byte that is not printable
// ASCII replaced by '?'. A refusal's reason often quotes what was refused (a sensor's name,
// a path), and a hostile packet may put invalid UTF-8 or terminal escapes there.
inline std::string printable(const std::string& text, std::size_t limit = 300) {
    std::string shown = text.substr(0, limit);
    for (char& c : shown) {
        if (c < 0x20 || c > 0x7e) c = '?';
    }
    if (text.size() > limit) shown += "...";
    return shown;
}

class Refusals {
public:
    // Each returns that channel's count of its kind so far (for worth_logging()). The reason
    // is kept as printable() makes it.
    uint64_t malformed(const std::string& channel, const std::string& why) {
        std::lock_guard lock(mutex_);
        ChannelRefusals& entry = entry_for(channel);
        entry.last = printable(why);
        return ++entry.malformed;
    }
    uint64_t implausible(const std::string& channel, const std::string& why) {
        std::lock_guard lock(mutex_);
        ChannelRefusals& entry = entry_for(channel);
        entry.last = printable(why);
        return ++entry.implausible;
    }

    std::vector<ChannelRefusals> snapshot() const {
        std::lock_guard lock(mutex_);
        std::vector<ChannelRefusals> all;
        for (const auto& [channel, entry] : by_channel_) all.push_back(entry);
        return all;
    }
    uint64_t total() const {
        std::lock_guard lock(mutex_);
        uint64_t sum = 0;
        for (const auto& [channel, entry] : by_channel_) sum += entry.malformed + entry.implausible;
        return sum;
    }

private:
    // Channels come from our own subscriptions, so the map stays as small as they are.
    ChannelRefusals& entry_for(const std::string& channel) {
        ChannelRefusals& entry = by_channel_[channel];
        entry.channel = channel;
        return entry;
    }

    mutable std::mutex mutex_;
    std::map<std::string, ChannelRefusals> by_channel_;
};

// Counts a message that did not decode, and logs it the first time and every 1000th, its
// reason shortened and printable.
inline void log_malformed(Refusals& refusals, spdlog::logger& log, const std::string& channel, std::size_t size,
                          const std::string& why) {
    const uint64_t count = refusals.malformed(channel, why);
    if (worth_logging(count)) {
        log.warn("dropped a malformed message on {} ({} bytes: {}); {} so far on that channel", printable(channel, 64),
                 size, printable(why), count);
    }
}

// Counts a message that cannot be true, and logs it likewise.
inline void log_implausible(Refusals& refusals, spdlog::logger& log, const std::string& channel, const std::string& why) {
    const uint64_t count = refusals.implausible(channel, why);
    if (worth_logging(count)) {
        log.warn("refused a message on {}: {}; {} so far on that channel", printable(channel, 64), printable(why), count);
    }
}

}  // namespace diddy
