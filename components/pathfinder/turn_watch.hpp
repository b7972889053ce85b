#pragma once
// Notices a compass that does not follow the robot's turns. While the pathfinder turns the
// robot in place, the motor model says how far it has turned (the calibrated turn rate times
// the time) and the compass says how far the bearing has moved. An uncalibrated XLoBorg
// compass, whose hard iron (tens of uT) outweighs the Earth's horizontal field (13.5 uT),
// swings a few degrees to and fro however far the robot turns: the bearing never reaches the
// one the navigator aims for, and the robot would turn without end. Judged over the whole
// turn, not per sample, so that the compass's noise (a degree or two) cannot decide: once the
// model has turned judge_after_deg, a measured turn below least_share of the model's (or the
// other way round) gives the turn up, and so does a turn the model has followed for most_deg
// without reaching its bearing (a navigator turns at most half a turn the shorter way).

#include <cstdint>
#include <optional>
#include <string>

namespace diddy::pathfinder {

struct TurnWatchSettings {
    double judge_after_deg = 90.0;  // the model's turn before the compass's is judged
    double least_share = 0.25;      // the compass must have followed at least this share of it
    double most_deg = 540.0;        // a turn given up however the compass followed (1.5 turns)
};

class TurnWatch {
public:
    explicit TurnWatch(TurnWatchSettings settings = {}) : settings_(settings) {}

    // One group of measurements. model_rate_dps: the motor model's turn rate (compass,
    // clockwise positive) over the dt_s before the group, 0 when the pathfinder did not turn
    // the robot in place; bearing_deg: the compass's, when the group has one. Returns why the
    // turn is given up, once; nothing while the compass follows it.
    std::optional<std::string> observe(double model_rate_dps, double dt_s, std::optional<double> bearing_deg);
    // Forget the turn under way (a new route, a clock that went back).
    void reset();

    double model_turn_deg() const { return model_deg_; }
    double measured_turn_deg() const { return measured_deg_; }

private:
    TurnWatchSettings settings_;
    int direction_ = 0;  // +1 clockwise, -1 counter-clockwise, 0 no turn under way
    double model_deg_ = 0.0;     // so far, >= 0
    double measured_deg_ = 0.0;  // so far, in the turn's direction (negative: the wrong way)
    std::optional<double> last_bearing_deg_;
};

}  // namespace diddy::pathfinder
