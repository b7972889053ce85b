#include "lcm_url.hpp"

#include <cstdlib>

namespace diddy::runtime {

std::string default_lcm_url() {
    const char* from_environment = std::getenv("LCM_DEFAULT_URL");
    return from_environment != nullptr && from_environment[0] != '\0' ? from_environment : kLcmDefaultUrl;
}

}  // namespace diddy::runtime
