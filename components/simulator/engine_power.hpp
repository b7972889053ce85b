#pragma once
// The engine power the simulated robot drives with: percent of full power per side.

#include <cstdint>

namespace diddy::simulator {

struct EnginePower {
    int left_percent = 0;
    int right_percent = 0;

    bool operator==(const EnginePower&) const = default;
};

inline constexpr int max_power_percent = 100;

struct ClampedPower {
    EnginePower power;
    bool clamped = false;  // a side was outside -100..100
};

// Limits each side to -100..100.
ClampedPower clamp_power(int left_percent, int right_percent);

// The thesis's four engine-power patterns (Figure 8.51); anything else drives as a plain
// differential drive.
enum class Motion { forward, brake, rotate_left, rotate_right, differential };

Motion classify(EnginePower power);

// The mean of |left| and |right| as a fraction of full power: 0 standing, 1 at full power on
// both sides, whichever way they turn (what the motors draw from the battery).
double mean_power_fraction(EnginePower power);

}  // namespace diddy::simulator
