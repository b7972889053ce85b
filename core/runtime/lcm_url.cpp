#include "lcm_url.hpp"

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

}  // namespace diddy::runtime
