// The framing between a host and its child hosts (core/host/isolation/child_protocol.hpp),
// over a real socket pair: what goes in comes out, byte for byte, however the stream is cut.

#include "isolation/child_protocol.hpp"

#include <catch2/catch.hpp>

#include <cstring>
#include <stdexcept>
#include <string>
#include <sys/socket.h>
#include <thread>
#include <unistd.h>

using namespace diddy::host::isolation;
using namespace std::chrono_literals;

namespace {

struct SocketPair {
    int host = -1;
    int child = -1;
    SocketPair() {
        int pair[2];
        if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, pair) != 0) throw std::runtime_error("socketpair");
        host = pair[0];
        child = pair[1];
    }
    ~SocketPair() {
        close_host();
        close_child();
    }
    void close_host() {
        if (host >= 0) ::close(host);
        host = -1;
    }
    void close_child() {
        if (child >= 0) ::close(child);
        child = -1;
    }
};

void write_all(int fd, const std::string& bytes) {
    std::size_t written = 0;
    while (written < bytes.size()) {
        const ssize_t n = ::send(fd, bytes.data() + written, bytes.size() - written, MSG_NOSIGNAL);
        if (n <= 0) throw std::runtime_error(std::string("send: ") + std::strerror(errno));
        written += static_cast<std::size_t>(n);
    }
}

std::string u32(uint32_t value) {
    std::string out;
    for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((value >> (8 * i)) & 0xff));
    return out;
}

}  // namespace

TEST_CASE("child protocol: a message goes through a socket pair intact with NUL bytes and empty fields") {
    SocketPair pair;
    const std::string binary("a\0b\0\0c\xff", 7);
    const Message sent{Kind::Construct, {binary, "", "name = 'x'\n"}};
    REQUIRE(send_message(pair.host, sent));
    MessageReader reader(pair.child);
    Message received;
    REQUIRE(reader.next(received, 1000ms) == MessageReader::Outcome::Message);
    CHECK(received.kind == Kind::Construct);
    REQUIRE(received.fields.size() == 3);
    CHECK(received.fields[0] == binary);
    CHECK(received.fields[0].size() == 7);
    CHECK(received.fields[1].empty());
    CHECK(received.fields[2] == "name = 'x'\n");
    CHECK(received.field(7).empty());  // absent: ""

    // A message of no fields at all.
    REQUIRE(send_message(pair.child, Message{Kind::Start, {}}));
    MessageReader back(pair.host);
    REQUIRE(back.next(received, 1000ms) == MessageReader::Outcome::Message);
    CHECK(received.kind == Kind::Start);
    CHECK(received.fields.empty());
}

TEST_CASE("child protocol: the frame is the length of the rest then the kind then each field with its length") {
    const std::string bytes = encode(Message{Kind::Saved, {"1", ""}});
    // 4 (length) + 1 (kind) + 4 + 1 + 4 + 0
    REQUIRE(bytes.size() == 14);
    CHECK(bytes.substr(0, 4) == u32(10));
    CHECK(static_cast<uint8_t>(bytes[4]) == static_cast<uint8_t>(Kind::Saved));
    CHECK(bytes.substr(5, 4) == u32(1));
    CHECK(bytes[9] == '1');
    CHECK(bytes.substr(10, 4) == u32(0));
}

TEST_CASE("child protocol: a saved state of 5 MB passes whole past any socket buffer") {
    SocketPair pair;
    std::string state(5u * 1024 * 1024, '\0');
    for (std::size_t i = 0; i < state.size(); ++i) state[i] = static_cast<char>((i * 131) & 0xff);
    bool sent = false;
    // More than a socket buffer holds: the writer blocks until the reader reads.
    std::thread writer([&] { sent = send_message(pair.child, Message{Kind::Saved, {"1", state}}); });
    MessageReader reader(pair.host);
    Message received;
    const auto outcome = reader.next(received, 10000ms);
    writer.join();
    CHECK(sent);
    REQUIRE(outcome == MessageReader::Outcome::Message);
    CHECK(received.kind == Kind::Saved);
    REQUIRE(received.fields.size() == 2);
    CHECK(received.fields[0] == "1");
    CHECK(received.fields[1].size() == state.size());
    CHECK(received.fields[1] == state);
}

TEST_CASE("child protocol: half a frame waits for the rest: Timeout then the whole message") {
    SocketPair pair;
    const std::string bytes = encode(Message{Kind::Done, {"1", "constructed", std::string("\0\0", 2)}});
    const std::size_t half = bytes.size() / 2;
    write_all(pair.child, bytes.substr(0, half));
    MessageReader reader(pair.host);
    Message received;
    CHECK(reader.next(received, 50ms) == MessageReader::Outcome::Timeout);
    // Not even the length whole: three bytes of the next frame's four.
    const std::string next = encode(Message{Kind::Pong, {}});
    write_all(pair.child, bytes.substr(half) + next.substr(0, 3));
    REQUIRE(reader.next(received, 1000ms) == MessageReader::Outcome::Message);
    CHECK(received.kind == Kind::Done);
    REQUIRE(received.fields.size() == 3);
    CHECK(received.fields[1] == "constructed");
    CHECK(received.fields[2] == std::string("\0\0", 2));
    CHECK(reader.next(received, 50ms) == MessageReader::Outcome::Timeout);
    write_all(pair.child, next.substr(3));
    REQUIRE(reader.next(received, 1000ms) == MessageReader::Outcome::Message);
    CHECK(received.kind == Kind::Pong);
}

TEST_CASE("child protocol: two messages in one write come out one at a time") {
    SocketPair pair;
    write_all(pair.child, encode(Message{Kind::Hello, {"echo", "1.1"}}) + encode(Message{Kind::Failed, {"why"}}));
    MessageReader reader(pair.host);
    Message received;
    REQUIRE(reader.next(received, 1000ms) == MessageReader::Outcome::Message);
    CHECK(received.kind == Kind::Hello);
    CHECK(received.field(0) == "echo");
    CHECK(received.field(1) == "1.1");
    REQUIRE(reader.next(received, 0ms) == MessageReader::Outcome::Message);  // buffered already
    CHECK(received.kind == Kind::Failed);
    CHECK(received.field(0) == "why");
}

TEST_CASE("child protocol: a frame longer than kMaxMessageBytes is Broken") {
    SocketPair pair;
    write_all(pair.child, u32(static_cast<uint32_t>(MessageReader::kMaxMessageBytes + 1)) + "x");
    MessageReader reader(pair.host);
    Message received;
    CHECK(reader.next(received, 1000ms) == MessageReader::Outcome::Broken);
}

TEST_CASE("child protocol: malformed frames are Broken") {
    SocketPair pair;
    MessageReader reader(pair.host);
    Message received;
    SECTION("a length of 0: not even a kind") {
        write_all(pair.child, u32(0));
        CHECK(reader.next(received, 1000ms) == MessageReader::Outcome::Broken);
    }
    SECTION("a field that runs past the end of its frame") {
        write_all(pair.child, u32(1 + 4 + 2) + std::string(1, static_cast<char>(Kind::Done)) + u32(100) + "ab");
        CHECK(reader.next(received, 1000ms) == MessageReader::Outcome::Broken);
    }
    SECTION("a field length cut short") {
        write_all(pair.child, u32(1 + 2) + std::string(1, static_cast<char>(Kind::Done)) + "ab");
        CHECK(reader.next(received, 1000ms) == MessageReader::Outcome::Broken);
    }
}

TEST_CASE("child protocol: the other end closing is Closed and sending to it is false without SIGPIPE") {
    SocketPair pair;
    MessageReader reader(pair.host);
    Message received;
    write_all(pair.child, encode(Message{Kind::LastWords, {"bye"}}));
    pair.close_child();
    // What was sent before the end is still read.
    REQUIRE(reader.next(received, 1000ms) == MessageReader::Outcome::Message);
    CHECK(received.field(0) == "bye");
    CHECK(reader.next(received, 1000ms) == MessageReader::Outcome::Closed);
    // SIGPIPE would end this test program here.
    CHECK_FALSE(send_message(pair.host, Message{Kind::Ping, {}}));
}
