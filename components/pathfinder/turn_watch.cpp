#include "turn_watch.hpp"

#include "text.hpp"

#include <diddy/bearing.hpp>

namespace diddy::pathfinder {

void TurnWatch::reset() {
    direction_ = 0;
    model_deg_ = 0.0;
    measured_deg_ = 0.0;
    last_bearing_deg_.reset();
}

std::optional<std::string> TurnWatch::observe(double model_rate_dps, double dt_s, std::optional<double> bearing_deg) {
    const int direction = model_rate_dps > 0.0 ? 1 : model_rate_dps < 0.0 ? -1 : 0;
    if (direction != direction_) {
        reset();
        direction_ = direction;
    }
    if (direction_ == 0) return std::nullopt;
    // The turn counts from the first bearing measured in it: the model's turn before it has
    // nothing to be compared with.
    if (last_bearing_deg_) model_deg_ += model_rate_dps * direction_ * dt_s;
    if (bearing_deg) {
        if (last_bearing_deg_) measured_deg_ += direction_ * wrap_turn_deg(*bearing_deg - *last_bearing_deg_);
        last_bearing_deg_ = bearing_deg;
    }
    const bool lagging = model_deg_ >= settings_.judge_after_deg && measured_deg_ < settings_.least_share * model_deg_;
    const bool endless = model_deg_ >= settings_.most_deg;
    if (!lagging && !endless) return std::nullopt;
    const std::string side = direction_ > 0 ? "right" : "left";
    std::string why = "turning " + side + ", the motor model has turned the robot " + number_text(model_deg_) +
                      " deg but the compass bearing moved " + number_text(measured_deg_) + " deg that way";
    why += lagging ? ": the bearing does not follow the turn"
                   : ": the bearing follows the turn but never reaches the one aimed for";
    why += ", and the robot would turn without end: stopped and the route dropped; the magnetometer needs "
           "calibrating: diddy-ctl calibrate magnetometer";
    if (endless && !lagging) why += " (or the turn rate: diddy-ctl calibrate rotation)";
    why += ", then send the destination again";
    reset();
    return why;
}

}  // namespace diddy::pathfinder
