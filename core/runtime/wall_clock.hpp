#pragma once
// The wall clock: microseconds since the Unix epoch. What a program stamps its own
// messages with, and the host's clock when sim time is off.

#include "diddy/clock.hpp"

#include <chrono>
#include <cstdint>

namespace diddy::runtime {

inline int64_t wall_utime() {
    using namespace std::chrono;
    return duration_cast<microseconds>(system_clock::now().time_since_epoch()).count();
}

class WallClock final : public Clock {
public:
    int64_t now_utime() const override { return wall_utime(); }
    bool simulated() const override { return false; }
};

}  // namespace diddy::runtime
