#pragma once
// Who may control the robot through the panel. Bound to a loopback address, only this
// machine's users reach the panel, as with diddy-ctl: no token. Bound to any other address,
// every control action needs the token, which the panel logs at start (as Jupyter does) or
// reads from a file; watching never needs it.

#include <optional>
#include <string>

namespace diddy::panel {

// 127.0.0.0/8, ::1 and "localhost".
bool is_loopback(const std::string& bind_address);

class AccessToken {
public:
    // No token needed (loopback).
    AccessToken() = default;
    // A token of 32 random hexadecimal digits.
    static AccessToken random();
    // The first line of `path`, without surrounding blanks. Throws std::runtime_error with the
    // path and the fix when it cannot be read or holds no token of at least 16 characters.
    static AccessToken from_file(const std::string& path);
    static AccessToken of(std::string token) { return AccessToken(std::move(token)); }

    bool required() const { return token_.has_value(); }
    const std::string& text() const { return *token_; }
    // Compares in time independent of where the texts differ.
    bool accepts(const std::string& offered) const;

private:
    explicit AccessToken(std::string token) : token_(std::move(token)) {}
    std::optional<std::string> token_;
};

}  // namespace diddy::panel
