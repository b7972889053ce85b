#include "lcm_url.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>

namespace diddy::runtime {

std::string default_lcm_url() {
    const char* from_environment = std::getenv("LCM_DEFAULT_URL");
    return from_environment != nullptr && from_environment[0] != '\0' ? from_environment : kLcmDefaultUrl;
}

std::string with_receive_buffer(std::string url) {
    if (url.empty()) url = default_lcm_url();
    if (url.rfind("udpm://", 0) != 0 || url.find("recv_buf_size") != std::string::npos) return url;
    return url + (url.find('?') == std::string::npos ? "?" : "&") + "recv_buf_size=4194304";
}

std::optional<int> udpm_port(const std::string& url) {
    const std::size_t colon = url.rfind(':');
    if (url.rfind("udpm://", 0) != 0 || colon == std::string::npos) return std::nullopt;
    const std::string digits = url.substr(colon + 1, url.find('?', colon) - colon - 1);
    const auto is_digit = [](unsigned char c) { return std::isdigit(c) != 0; };
    if (digits.empty() || digits.size() > 5 || !std::all_of(digits.begin(), digits.end(), is_digit)) {
        return std::nullopt;
    }
    return std::stoi(digits);
}

}  // namespace diddy::runtime
