#pragma once
// The clock a host hands to its components. Control and integration code reads time
// only from here, so that a simulated clock can replace the wall clock.

#include <cstdint>

namespace diddy {

// No utime of diddy's is further from 0 than 2^53 µs (285 years: the wall clock until the
// year 2255, any simulated time). One that is can only be forged, and refusing it keeps
// every sum and difference of two utimes far from overflowing.
inline constexpr int64_t kMaxUtime = int64_t{1} << 53;
inline bool utime_in_range(int64_t utime) { return utime >= -kMaxUtime && utime <= kMaxUtime; }

class Clock {
public:
    virtual ~Clock() = default;
    // Microseconds: since the Unix epoch on the wall clock, the simulator's time with sim time on.
    virtual int64_t now_utime() const = 0;
    // True with sim time on: then the simulator owns time and publishes it on DIDDY_CLOCK.
    virtual bool simulated() const = 0;
};

}  // namespace diddy
