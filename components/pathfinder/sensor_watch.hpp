#pragma once
// Notices when a sensor the estimate needs falls silent. The estimate needs two inputs, the
// bearing (a magnetometer) and the forward acceleration (an accelerometer), and each is
// watched on its own: a compass that stops while the robot turns must stop the robot even
// though the accelerometer goes on. Watching starts with the first measurement of any kind;
// from then on an input is silent when the clock is more than stale_after past its newest
// measurement (or past the first measurement, for an input never heard). The clock is the
// host's (the simulator's with sim time on), so a paused simulation is not silent.

#include "sample.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace diddy::pathfinder {

enum class Input { bearing, acceleration };
const char* input_name(Input input);  // "bearing", "acceleration"

struct InputFreshness {
    std::optional<int64_t> newest_utime;  // of the newest measurement that brought it
    std::string sensor;                   // the sensor that brought it ("" before any)
};

struct Silence {
    Input input;
    std::string sensor;  // the one that brought it last, "" when it never came
    int64_t silent_us;   // since its newest measurement, or since watching started
};

class SensorWatch {
public:
    enum class Change { none, became_stale, became_fresh };

    explicit SensorWatch(int64_t stale_after_us) : stale_after_us_(stale_after_us) {}

    // A usable measurement from `sensor` with this sample arrived; now_utime is the clock now.
    Change observe(const std::string& sensor, const Sample& sample, int64_t now_utime);
    // The periodic check.
    Change check(int64_t now_utime);

    // True while some input is silent: the robot is held stopped.
    bool stale() const { return stale_; }
    // The inputs silent now (none before the first measurement).
    std::vector<Silence> silences(int64_t now_utime) const;

    // For a reload.
    struct State {
        std::optional<int64_t> started_utime;
        InputFreshness bearing;
        InputFreshness acceleration;
    };
    State state() const { return {started_utime_, bearing_, acceleration_}; }
    void restore(const State& state);

private:
    Change settle(int64_t now_utime);

    int64_t stale_after_us_;
    std::optional<int64_t> started_utime_;
    InputFreshness bearing_;
    InputFreshness acceleration_;
    bool stale_ = false;
};

}  // namespace diddy::pathfinder
