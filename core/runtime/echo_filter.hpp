#pragma once
// Recognises the copies of its own messages that LCM hands back to the Bus that sent them.
//
// A Bus with in-host delivery hands each message it publishes to its own subscribers at once,
// and publishes it on LCM for everyone else. LCM loops every datagram back to its sender too
// (the multicast loopback every other process on the machine relies on), so that copy must
// not be delivered a second time. LCM's receive callback carries no sender address, so a copy
// is recognised by what it is: just before its wire sender hands a message to LCM, the Bus
// notes the channel, the size and a 64-bit hash of the bytes (at the send, not at publish(), so
// that a message queued behind a burst has the whole window); a received message matching a
// noted one consumes that note and is dropped. Why this is safe:
//
//   - Two hosts publishing the same bytes on one channel: each host notes only what it sent,
//     so it drops one copy per message it sent and delivers the other host's. If the other
//     host's copy arrives first, that one is dropped in place of the echo and the echo is
//     delivered: the same bytes, so every subscriber still gets each message exactly once.
//   - A process that is not a host (diddy-ctl, Python, lcm-logger's replay) notes nothing, so
//     its messages are delivered as they come; one equal to a note is equal to that message.
//   - LCM fragments a large message and hands it over only whole, so a note matches the
//     reassembled bytes; a message that lost a fragment never arrives and its note expires.
//   - An echo that never comes (LCM lost the datagram) leaves a note that expires after
//     `window`; until then it could drop one other process's message of the very same bytes
//     on that channel, the loss that message would then have had anyway. Expired notes are
//     counted (unheard()).
//
// A hash collision of two different messages of the same size on one channel within the
// window (2^-64 for a pair) would drop one. Safe from any thread.

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <unordered_map>

namespace diddy::runtime {

class EchoFilter {
public:
    using TimePoint = std::chrono::steady_clock::time_point;
    using Now = std::function<TimePoint()>;

    // Far longer than LCM ever takes to loop a datagram back once it is sent, even behind a burst.
    static constexpr std::chrono::milliseconds kDefaultWindow{2000};
    // Notes kept per channel at most (a burst faster than LCM can loop back): the oldest goes.
    static constexpr std::size_t kMaxPendingPerChannel = 65536;

    explicit EchoFilter(std::chrono::milliseconds window = kDefaultWindow,
                        Now now = [] { return std::chrono::steady_clock::now(); });

    // Called just before the message goes to LCM (on the Bus's wire sender thread).
    void sent(const std::string& channel, const void* data, std::size_t size);
    // True when the message is the copy of one sent here, whose note it consumes.
    bool is_echo(const std::string& channel, const void* data, std::size_t size);

    // Notes that expired (or were pushed out) without their copy coming back, by now (also
    // on a channel that has gone quiet since).
    uint64_t unheard() const;
    std::size_t pending() const;

private:
    struct Note {
        uint64_t hash;
        std::size_t size;
        TimePoint sent_at;
    };
    void expire(std::deque<Note>& notes, TimePoint now) const;  // with mutex_ held
    void expire_all() const;                                     // with mutex_ held

    const std::chrono::milliseconds window_;
    const Now now_;
    mutable std::mutex mutex_;
    // Mutable: counting by now expires what is due, also from const readers.
    mutable std::unordered_map<std::string, std::deque<Note>> by_channel_;
    mutable uint64_t unheard_ = 0;
};

}  // namespace diddy::runtime
