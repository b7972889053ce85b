#pragma once
// One policy for events that can repeat without end (a rejected reading, a malformed
// packet, a refused command): log the first occurrence, then every 1000th, each line
// saying how many so far, so that a flood of them never floods the log.

#include <cstdint>

namespace diddy {

inline constexpr uint64_t kLogEveryNth = 1000;

// True when the occurrence numbered `count` (1 for the first) deserves a log line.
inline bool worth_logging(uint64_t count) { return count == 1 || count % kLogEveryNth == 0; }

}  // namespace diddy
