#pragma once
// The default clock: microseconds since the Unix epoch.

#include "diddy/clock.hpp"

#include <chrono>

namespace diddy::host {

class WallClock final : public Clock {
public:
    int64_t now_utime() const override {
        using namespace std::chrono;
        return duration_cast<microseconds>(system_clock::now().time_since_epoch()).count();
    }
    bool simulated() const override { return false; }
};

}  // namespace diddy::host
