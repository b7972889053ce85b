#include "lcm_url.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>

using diddy::runtime::with_receive_buffer;

TEST_CASE("lcm url: a multicast URL gets a 4 MB receive buffer", "[lcm_url]") {
    CHECK(with_receive_buffer("udpm://239.255.76.67:7701?ttl=0") ==
          "udpm://239.255.76.67:7701?ttl=0&recv_buf_size=4194304");
    CHECK(with_receive_buffer("udpm://239.255.76.67:7701") == "udpm://239.255.76.67:7701?recv_buf_size=4194304");
}

TEST_CASE("lcm url: a URL that names its buffer, or another transport, is left as it is", "[lcm_url]") {
    CHECK(with_receive_buffer("udpm://239.255.76.67:7701?ttl=0&recv_buf_size=1000") ==
          "udpm://239.255.76.67:7701?ttl=0&recv_buf_size=1000");
    CHECK(with_receive_buffer("memq://") == "memq://");
}

TEST_CASE("lcm url: no URL means $LCM_DEFAULT_URL's, with the buffer", "[lcm_url]") {
    const char* before = std::getenv("LCM_DEFAULT_URL");
    const std::string kept = before != nullptr ? before : "";
    ::setenv("LCM_DEFAULT_URL", "udpm://239.255.76.67:7702?ttl=0", 1);
    const std::string url = with_receive_buffer("");
    if (before != nullptr) ::setenv("LCM_DEFAULT_URL", kept.c_str(), 1); else ::unsetenv("LCM_DEFAULT_URL");
    CHECK(url == "udpm://239.255.76.67:7702?ttl=0&recv_buf_size=4194304");
}

TEST_CASE("lcm url: the port of a multicast URL, none of another transport", "[lcm_url]") {
    CHECK(diddy::runtime::udpm_port("udpm://239.255.76.67:7701?ttl=0") == 7701);
    CHECK(diddy::runtime::udpm_port("udpm://239.255.76.67:7667") == 7667);
    CHECK_FALSE(diddy::runtime::udpm_port("udpm://239.255.76.67?ttl=0").has_value());
    CHECK_FALSE(diddy::runtime::udpm_port("udpm://239.255.76.67:77x1").has_value());
    CHECK_FALSE(diddy::runtime::udpm_port("udpm://239.255.76.67:123456").has_value());
    CHECK_FALSE(diddy::runtime::udpm_port("memq://").has_value());
}
