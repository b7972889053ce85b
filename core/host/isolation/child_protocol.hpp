#pragma once
// What a host and its child host say to each other over their socket pair: a stream of
// messages, each a kind and a few strings (a name, a TOML table, a saved state).
//
// Framing: u32 length of the rest (little-endian), u8 kind, then per field a u32 length and
// its bytes. A stream socket rather than a datagram one: a saved state may be megabytes,
// past what one datagram of a Unix socket may carry.

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

namespace diddy::host::isolation {

enum class Kind : uint8_t {
    // host -> child
    Construct = 1,     // [instance name, config as TOML]
    Start = 2,
    Stop = 3,
    SaveState = 4,     // after Stop: reply Done [has ("1"/"0"), state]
    RestoreState = 5,  // [state]
    Ping = 6,          // answered with Pong from the component's own thread
    SaveNow = 7,       // while ACTIVE, on the component's thread: answered with Saved
    Exit = 8,          // destroy the component, close its library, reply Done [unmapped ("1"/"0")], exit
    // child -> host
    Hello = 20,        // [component name, version]: its library is open
    Done = 21,         // [ok ("1"/"0"), message, more fields by command]: the answer to a command
    Pong = 22,         // [encoded channel_refusals_t...]: alive, and what it refused so far
    Saved = 23,        // [has ("1"/"0"), state]
    Failed = 24,       // [why]: a handler threw (the child stays up; the host decides)
    Problem = 25,      // [problem, "" when over]
    LastWords = 26,    // [why]: written just before the child aborts (an escaped exception)
};

struct Message {
    Kind kind;
    std::vector<std::string> fields;

    const std::string& field(std::size_t index) const;  // "" when absent
};

// The whole message, framed.
std::string encode(const Message& message);

// Writes one message; false when the other side is gone. Never raises SIGPIPE.
bool send_message(int fd, const Message& message);

// Reads messages off a stream socket, buffering partial ones.
class MessageReader {
public:
    explicit MessageReader(int fd) : fd_(fd) {}
    enum class Outcome { Message, Timeout, Closed, Broken };
    // Waits up to `timeout` (negative: for ever) for the next whole message. Broken: a frame
    // that cannot be one (longer than kMaxMessageBytes, or fields past its end); nothing can
    // be read after it.
    Outcome next(Message& message, std::chrono::milliseconds timeout);

    static constexpr std::size_t kMaxMessageBytes = 256u * 1024 * 1024;

private:
    bool take(Message& message, bool& broken);
    int fd_;
    std::string buffer_;
};

}  // namespace diddy::host::isolation
