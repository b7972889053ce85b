#pragma once
// The bytes an LCM-generated message is sent as: exactly those encode() wrote. For a string
// with a NUL in it LCM writes fewer than getEncodedSize() says, and the zeros after them
// would make every receiver refuse the message.

#include <optional>
#include <string>

namespace diddy {

// Empty when the message cannot be encoded (LCM's encode() failed).
template <class Message>
std::optional<std::string> encoded(const Message& message) {
    std::string buffer(static_cast<std::size_t>(message.getEncodedSize()), '\0');
    const int written = message.encode(buffer.data(), 0, static_cast<int>(buffer.size()));
    if (written < 0) return std::nullopt;
    buffer.resize(static_cast<std::size_t>(written));
    return buffer;
}

}  // namespace diddy
