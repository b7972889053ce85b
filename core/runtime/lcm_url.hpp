#pragma once
// Which LCM bus a program joins when it is given no URL.

#include <optional>
#include <string>

namespace diddy::runtime {

// LCM's own default: multicast on this machine only (ttl=0).
inline constexpr const char* kLcmDefaultUrl = "udpm://239.255.76.67:7667?ttl=0";

// $LCM_DEFAULT_URL when set, else kLcmDefaultUrl: the same rule as LCM's own tools.
std::string default_lcm_url();

// `url` ("" = default_lcm_url()) with a 4 MB receive buffer unless it names one: with the
// kernel's default (~200 KB, a few hundred small datagrams) a process that shares a busy bus
// (a lockstep simulation sends thousands of datagrams a second to every socket on the group)
// loses what it waits for in a scheduling hiccup: the writer its measurements, diddy-ctl a
// reply. The kernel caps it at net.core.rmem_max. Other transports are returned unchanged.
std::string with_receive_buffer(std::string url);

// The port of a udpm:// URL ("udpm://239.255.76.67:7701?ttl=0" is 7701), or none for another
// transport or a URL without one.
std::optional<int> udpm_port(const std::string& url);

}  // namespace diddy::runtime
