#pragma once
// A receiver's refusals as the bus carries them in a status (channel_refusals_t).

#include <diddy/channel_refusals_t.hpp>
#include <diddy/refusals.hpp>

#include <vector>

namespace diddy::runtime {

inline std::vector<channel_refusals_t> refusals_message(const std::vector<ChannelRefusals>& refusals) {
    std::vector<channel_refusals_t> all;
    for (const ChannelRefusals& refused : refusals) {
        channel_refusals_t entry{};
        entry.channel = refused.channel;
        entry.malformed = static_cast<int64_t>(refused.malformed);
        entry.implausible = static_cast<int64_t>(refused.implausible);
        entry.last = refused.last;
        all.push_back(entry);
    }
    return all;
}

}  // namespace diddy::runtime
