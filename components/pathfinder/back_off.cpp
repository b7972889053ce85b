#include "back_off.hpp"

#include "text.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace diddy::pathfinder {
namespace {

// Shorter than this is no back-off: the robot would not get clear of anything.
constexpr double kLeastBackOffM = 0.01;

std::string metres(double value) { return number_text(std::round(value * 1000.0) / 1000.0) + " m"; }

}  // namespace

void BackOff::track(MovementState driven, const Estimate& estimate) {
    if (driven == MovementState::rotate_left || driven == MovementState::rotate_right) {
        straight_m_ = 0.0;  // turned in place: what lies behind now is ground it has not covered
    } else if (last_) {
        // Along the bearing: forward adds ground behind, reversing uses it up.
        const double bearing = estimate.bearing_deg * std::numbers::pi / 180.0;
        const double along = (estimate.x - last_->x) * std::sin(bearing) + (estimate.y - last_->y) * std::cos(bearing);
        straight_m_ = std::max(0.0, straight_m_ + along);
    }
    last_ = estimate;
}

bool BackOff::exhausted(const Waypoint& destination) const {
    return destination_ && *destination_ == destination && tries_ >= settings_.tries;
}

BackOffStep BackOff::begin(const Echo& ahead, const Estimate& estimate, const Waypoint& destination, int64_t utime) {
    if (settings_.back_off_m <= 0.0 || ahead.range_m >= settings_.clear_ahead_m) return {};
    if (!destination_ || *destination_ != destination) {
        destination_ = destination;
        tries_ = 0;
    }
    if (exhausted(destination)) {
        return {false, "backed off " + std::to_string(tries_) + (tries_ == 1 ? " time" : " times") +
                           " on the way to (" + number_text(destination.x) + ", " + number_text(destination.y) +
                           ") and stopped short again (back_off_tries " + std::to_string(settings_.tries) +
                           "): stays stopped; clear the way or send another goal"};
    }
    const double room = std::min(settings_.back_off_m, straight_m_);
    if (room < kLeastBackOffM) {
        return {false, "cannot back off: it has not driven forward since it started or last turned in place, so "
                       "nothing says the ground behind it is clear; stays stopped: clear the way or send another goal"};
    }
    active_ = true;
    began_x_ = estimate.x;
    began_y_ = estimate.y;
    began_utime_ = utime;
    limit_m_ = room;
    ++tries_;
    ++total_;
    return {true, "backing off: " + ahead.sensor + " reads " + metres(ahead.range_m) + " ahead, nearer than back_off_clear_m " +
                      number_text(settings_.clear_ahead_m) + "; reversing at most " + metres(room) + " (try " +
                      std::to_string(tries_) + " of " + std::to_string(settings_.tries) + ")"};
}

BackOffStep BackOff::step(const Estimate& estimate, const std::optional<Echo>& ahead,
                          const std::optional<std::string>& rear_stop, int64_t utime) {
    const double gone = std::hypot(estimate.x - began_x_, estimate.y - began_y_);
    // Where it would stop, braking now from its speed backwards.
    const double braking = settings_.braking_mps2 > 0.0
                               ? estimate.velocity_mps * estimate.velocity_mps / (2.0 * settings_.braking_mps2)
                               : 0.0;
    std::string why;
    if (rear_stop) {
        why = *rear_stop;
    } else if (gone + braking >= limit_m_) {
        why = "as far as it may (" + metres(limit_m_) + ")";
    } else if (!ahead || ahead->range_m >= settings_.clear_ahead_m) {
        why = "clear ahead";
    } else if (utime - began_utime_ >= settings_.longest_us) {
        why = "given up after " + number_text(static_cast<double>(settings_.longest_us) / 1e6) +
              " s (is something holding it, or is the estimate not moving?)";
    }
    if (why.empty()) return {true, ""};
    active_ = false;
    return {false, "backed off " + metres(gone) + ", " + why + ": planning again from (" + number_text(estimate.x) +
                       ", " + number_text(estimate.y) + ")"};
}

}  // namespace diddy::pathfinder
