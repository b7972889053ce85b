#pragma once
// What a receiver refused, per channel: messages that did not decode (malformed) and
// messages that decoded but could not be true (implausible). Hosts, components and
// diddy-dbwriter count here and show it in their status (channel_refusals_t).
// Safe from any thread.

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

class Refusals {
public:
    // Each returns that channel's count of its kind so far (for worth_logging()).
    uint64_t malformed(const std::string& channel, const std::string& why) {
        std::lock_guard lock(mutex_);
        ChannelRefusals& entry = entry_for(channel);
        entry.last = why;
        return ++entry.malformed;
    }
    uint64_t implausible(const std::string& channel, const std::string& why) {
        std::lock_guard lock(mutex_);
        ChannelRefusals& entry = entry_for(channel);
        entry.last = why;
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

}  // namespace diddy
