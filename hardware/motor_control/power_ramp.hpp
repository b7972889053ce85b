#pragma once
// A motor's output may change by at most `slew_per_s` per second (0: at once): a reversal at
// full power drawn at once dips the 5 V rail, and a dip resets the board (PiBorg suggests
// ramping). Turning off is never ramped: stopping must be immediate.

namespace diddy::hw {

class PowerRamp {
public:
    explicit PowerRamp(double slew_per_s) : slew_per_s_(slew_per_s) {}

    // The output after dt_s heading from `current` to `target`.
    double step(double current, double target, double dt_s) const;

private:
    double slew_per_s_;
};

}  // namespace diddy::hw
