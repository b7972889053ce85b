#pragma once
// The clock a host hands to its components. Control and integration code reads time
// only from here, so that a simulated clock can replace the wall clock.

#include <cstdint>

namespace diddy {

class Clock {
public:
    virtual ~Clock() = default;
    // Microseconds: since the Unix epoch on the wall clock, the simulator's time with sim time on.
    virtual int64_t now_utime() const = 0;
    // True with sim time on: then the simulator owns time and publishes it on DIDDY_CLOCK.
    virtual bool simulated() const = 0;
};

}  // namespace diddy
