#pragma once
// Which LCM bus a program joins when it is given no URL.

#include <string>

namespace diddy::runtime {

// LCM's own default: multicast on this machine only (ttl=0).
inline constexpr const char* kLcmDefaultUrl = "udpm://239.255.76.67:7667?ttl=0";

// $LCM_DEFAULT_URL when set, else kLcmDefaultUrl: the same rule as LCM's own tools.
std::string default_lcm_url();

}  // namespace diddy::runtime
