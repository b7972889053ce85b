// Who may control the robot through the panel.

#include "access_token.hpp"

#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <set>
#include <unistd.h>

using namespace diddy::panel;
using Catch::Matchers::Contains;

TEST_CASE("access token: loopback addresses need none, every other address does", "[token]") {
    for (const char* address : {"127.0.0.1", "127.1.2.3", "::1", "localhost"}) CHECK(is_loopback(address));
    for (const char* address : {"0.0.0.0", "192.168.1.20", "::", "10.0.0.1", "diddyborg.local", "128.0.0.1"}) {
        CHECK_FALSE(is_loopback(address));
    }
    CHECK_FALSE(AccessToken().required());
    CHECK(AccessToken().accepts(""));
}

TEST_CASE("access token: a random token is 32 hex digits, new each time, and only it is accepted", "[token]") {
    const AccessToken token = AccessToken::random();
    REQUIRE(token.required());
    CHECK(token.text().size() == 32);
    CHECK(token.text().find_first_not_of("0123456789abcdef") == std::string::npos);
    CHECK(AccessToken::random().text() != token.text());
    CHECK(token.accepts(token.text()));
    CHECK_FALSE(token.accepts(""));
    CHECK_FALSE(token.accepts(token.text().substr(0, 31)));
    CHECK_FALSE(token.accepts(token.text() + "0"));
    std::string wrong = token.text();
    wrong[31] = wrong[31] == 'a' ? 'b' : 'a';
    CHECK_FALSE(token.accepts(wrong));
}

TEST_CASE("access token: from a file, its first line; a missing or short one says how to make one", "[token]") {
    const std::string path = "/tmp/diddy-token-test-" + std::to_string(getpid());
    std::ofstream(path) << "  0123456789abcdef0123  \nsecond line\n";
    CHECK(AccessToken::from_file(path).text() == "0123456789abcdef0123");
    std::ofstream(path) << "short\n";
    CHECK_THROWS_WITH(AccessToken::from_file(path), Contains("a token of 5 characters") && Contains("at least 16"));
    std::ofstream(path) << "\n";
    CHECK_THROWS_WITH(AccessToken::from_file(path), Contains("holds no token"));
    std::remove(path.c_str());
    CHECK_THROWS_WITH(AccessToken::from_file(path), Contains("cannot be read") && Contains("openssl rand -hex 16"));
}
