#include "child_protocol.hpp"

#include <cerrno>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

namespace diddy::host::isolation {
namespace {

void put_u32(std::string& out, uint32_t value) {
    for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((value >> (8 * i)) & 0xff));
}

uint32_t get_u32(const std::string& in, std::size_t at) {
    uint32_t value = 0;
    for (int i = 0; i < 4; ++i) value |= static_cast<uint32_t>(static_cast<unsigned char>(in[at + i])) << (8 * i);
    return value;
}

}  // namespace

const std::string& Message::field(std::size_t index) const {
    static const std::string none;
    return index < fields.size() ? fields[index] : none;
}

std::string encode(const Message& message) {
    std::string body;
    body.push_back(static_cast<char>(message.kind));
    for (const std::string& field : message.fields) {
        put_u32(body, static_cast<uint32_t>(field.size()));
        body += field;
    }
    std::string framed;
    put_u32(framed, static_cast<uint32_t>(body.size()));
    return framed + body;
}

bool send_message(int fd, const Message& message) {
    const std::string bytes = encode(message);
    std::size_t sent = 0;
    while (sent < bytes.size()) {
        const ssize_t n = ::send(fd, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        sent += static_cast<std::size_t>(n);
    }
    return true;
}

bool MessageReader::take(Message& message, bool& broken) {
    if (buffer_.size() < 4) return false;
    const uint32_t length = get_u32(buffer_, 0);
    if (length == 0 || length > kMaxMessageBytes) {
        broken = true;
        return false;
    }
    if (buffer_.size() < 4 + static_cast<std::size_t>(length)) return false;
    message.kind = static_cast<Kind>(buffer_[4]);
    message.fields.clear();
    std::size_t at = 5;
    const std::size_t end = 4 + static_cast<std::size_t>(length);
    while (at < end) {
        if (end - at < 4 || end - at - 4 < get_u32(buffer_, at)) {
            broken = true;
            return false;
        }
        const uint32_t size = get_u32(buffer_, at);
        message.fields.emplace_back(buffer_, at + 4, size);
        at += 4 + size;
    }
    buffer_.erase(0, end);
    return true;
}

MessageReader::Outcome MessageReader::next(Message& message, std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    for (;;) {
        bool broken = false;
        if (take(message, broken)) return Outcome::Message;
        if (broken) return Outcome::Broken;
        int wait_ms = -1;
        if (timeout.count() >= 0) {
            const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
            if (left.count() <= 0) return Outcome::Timeout;
            wait_ms = static_cast<int>(left.count());
        }
        pollfd ready{fd_, POLLIN, 0};
        const int polled = ::poll(&ready, 1, wait_ms);
        if (polled < 0 && errno == EINTR) continue;
        if (polled < 0) return Outcome::Closed;
        if (polled == 0) return Outcome::Timeout;
        char chunk[65536];
        const ssize_t n = ::recv(fd_, chunk, sizeof chunk, 0);
        if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
        if (n <= 0) return Outcome::Closed;
        buffer_.append(chunk, static_cast<std::size_t>(n));
    }
}

}  // namespace diddy::host::isolation
