#include "echo_filter.hpp"

#include <algorithm>
#include <string_view>

namespace diddy::runtime {

namespace {

uint64_t hash_of(const void* data, std::size_t size) {
    return std::hash<std::string_view>{}(std::string_view(static_cast<const char*>(data), size));
}

}  // namespace

EchoFilter::EchoFilter(std::chrono::milliseconds window, Now now) : window_(window), now_(std::move(now)) {}

void EchoFilter::sent(const std::string& channel, const void* data, std::size_t size) {
    const Note note{hash_of(data, size), size, now_()};
    std::lock_guard lock(mutex_);
    std::deque<Note>& notes = by_channel_[channel];
    expire(notes, note.sent_at);
    if (notes.size() >= kMaxPendingPerChannel) {
        notes.pop_front();
        ++unheard_;
    }
    notes.push_back(note);
}

bool EchoFilter::is_echo(const std::string& channel, const void* data, std::size_t size) {
    const uint64_t hash = hash_of(data, size);
    std::lock_guard lock(mutex_);
    auto found = by_channel_.find(channel);
    if (found == by_channel_.end()) return false;
    std::deque<Note>& notes = found->second;
    expire(notes, now_());
    // Copies come back in the order they were sent, so the match is almost always the first
    // note; an earlier one is not dropped on a later match: its copy may still be coming.
    auto match = std::find_if(notes.begin(), notes.end(),
                              [&](const Note& note) { return note.hash == hash && note.size == size; });
    if (match == notes.end()) return false;
    notes.erase(match);
    return true;
}

void EchoFilter::expire_all() const {
    const TimePoint now = now_();
    for (auto& [channel, notes] : by_channel_) expire(notes, now);
}

void EchoFilter::expire(std::deque<Note>& notes, TimePoint now) const {
    while (!notes.empty() && now - notes.front().sent_at > window_) {
        notes.pop_front();
        ++unheard_;
    }
}

uint64_t EchoFilter::unheard() const {
    std::lock_guard lock(mutex_);
    expire_all();
    return unheard_;
}

std::size_t EchoFilter::pending() const {
    std::lock_guard lock(mutex_);
    expire_all();
    std::size_t total = 0;
    for (const auto& [channel, notes] : by_channel_) total += notes.size();
    return total;
}

}  // namespace diddy::runtime
