#pragma once
// The bytes an LCM-generated message is sent as: exactly those encode() wrote. For a string
// with a NUL in it LCM writes fewer than getEncodedSize() says, and the zeros after them
// would make every receiver refuse the message. encoded() returns them as a string;
// with_encoded() hands them to a call, from the stack when they are few (a publish's path).

#include <cstddef>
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

// A message of at most this many bytes is encoded on the stack by with_encoded(): every diddy
// message a step publishes is (a measurement is about 100 bytes, a host's status is not).
inline constexpr std::size_t kEncodedOnStack = 512;

// Calls use(data, size) with the same bytes encoded() gives, valid during the call: encoded in
// a buffer on the stack when they fit kEncodedOnStack, so that publishing allocates nothing,
// else as encoded() does. False, and use is not called, when the message cannot be encoded.
template <class Message, class Use>
bool with_encoded(const Message& message, Use&& use) {
    const int size = message.getEncodedSize();
    if (size >= 0 && static_cast<std::size_t>(size) <= kEncodedOnStack) {
        char buffer[kEncodedOnStack];
        const int written = message.encode(buffer, 0, size);
        if (written < 0) return false;
        use(static_cast<const void*>(buffer), static_cast<std::size_t>(written));
        return true;
    }
    const std::optional<std::string> bytes = encoded(message);
    if (!bytes) return false;
    use(static_cast<const void*>(bytes->data()), bytes->size());
    return true;
}

}  // namespace diddy
