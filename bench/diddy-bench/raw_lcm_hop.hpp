#pragma once
// The baseline: the same messages at the same rate over the same kind of URL, between two
// plain lcm_t in this process (one publishes, one subscribes on a thread of its own),
// with no diddy host in between. Each diddy hop is reported as a ratio of this one.

#include "hop_samples.hpp"

#include <string>

namespace diddy::bench {

HopMeasurement measure_raw_lcm_hop(const std::string& lcm_url, int64_t count, double rate_hz);

}  // namespace diddy::bench
