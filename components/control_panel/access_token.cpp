#include "access_token.hpp"

#include <arpa/inet.h>

#include <fstream>
#include <random>
#include <stdexcept>

namespace diddy::panel {

bool is_loopback(const std::string& bind_address) {
    if (bind_address == "localhost") return true;
    in_addr v4{};
    if (inet_pton(AF_INET, bind_address.c_str(), &v4) == 1) return (ntohl(v4.s_addr) >> 24) == 127;
    in6_addr v6{};
    if (inet_pton(AF_INET6, bind_address.c_str(), &v6) == 1) return IN6_IS_ADDR_LOOPBACK(&v6);
    return false;
}

AccessToken AccessToken::random() {
    std::random_device device;  // the system's random source: not guessable from the time
    static constexpr char digits[] = "0123456789abcdef";
    std::string token;
    for (int i = 0; i < 4; ++i) {
        uint32_t bits = device();
        for (int j = 0; j < 8; ++j, bits >>= 4) token += digits[bits & 0xF];
    }
    return AccessToken(token);
}

AccessToken AccessToken::from_file(const std::string& path) {
    std::ifstream file(path);
    if (!file) {
        throw std::runtime_error("token_file = \"" + path +
                                 "\" cannot be read: write a token of at least 16 characters into it "
                                 "(e.g. `openssl rand -hex 16 > " + path + "`), or remove the key for a random one");
    }
    std::string line;
    std::getline(file, line);
    const auto first = line.find_first_not_of(" \t\r");
    const auto last = line.find_last_not_of(" \t\r");
    const std::string token = first == std::string::npos ? "" : line.substr(first, last - first + 1);
    if (token.size() < 16) {
        throw std::runtime_error("token_file = \"" + path + "\" holds " +
                                 (token.empty() ? std::string("no token")
                                                : "a token of " + std::to_string(token.size()) + " characters") +
                                 ": write one of at least 16 characters on its first line (e.g. `openssl rand -hex 16 > " +
                                 path + "`)");
    }
    return AccessToken(token);
}

bool AccessToken::accepts(const std::string& offered) const {
    if (!token_) return true;
    const std::string& token = *token_;
    unsigned char difference = offered.size() == token.size() ? 0 : 1;
    for (std::size_t i = 0; i < token.size(); ++i) {
        difference |= static_cast<unsigned char>(token[i] ^ (i < offered.size() ? offered[i] : 0));
    }
    return difference == 0;
}

}  // namespace diddy::panel
