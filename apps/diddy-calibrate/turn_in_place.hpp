#pragma once
// A turn of a magnetometer calibration: publishes engine power on DIDDY_ENGINE_POWER often
// enough for the motor drivers' deadman (250 ms), turning the robot in place one way, while a
// running circle fit of the samples says how far round it has come (counted only once the
// samples scatter less than 10 % of its radius about it); until a full turn, the time
// limit, a signal (SIGINT, SIGTERM, SIGHUP) or the sensor's silence. It does not stop the
// motors itself: brake() does, and the caller calls it however the turn ended. The running
// fit takes every sample the recorder holds: record() anew before each turn.

#include "bus.hpp"
#include "drive_control.hpp"
#include "channel_recorders.hpp"

#include "plane_point.hpp"
#include "turn_coverage.hpp"

#include <chrono>
#include <csignal>
#include <ostream>
#include <vector>

namespace diddy::ctl {

// Counter-clockwise: left -P, right +P; clockwise: left +P, right -P. The motors' field at the
// compass is opposite in the two (each side's current reversed).
enum class TurnDirection { counter_clockwise, clockwise };

// "counter-clockwise", "clockwise"
const char* direction_name(TurnDirection direction);
// The engine power per side of a turn at `power_percent`.
int left_percent(TurnDirection direction, int power_percent);
int right_percent(TurnDirection direction, int power_percent);

struct TurnSettings {
    int power_percent = 30;                          // per side
    TurnDirection direction = TurnDirection::counter_clockwise;
    std::chrono::milliseconds within{120'000};      // --seconds: for this turn
    std::chrono::milliseconds period = kPowerPeriod; // between engine powers: 25 Hz
    std::chrono::milliseconds silent_after{2'000};   // no sample for this long: the sensor is gone
    sigset_t signals{};                              // blocked in every thread; ends the turn
    std::ostream* progress = nullptr;                // "90 deg", "180 deg", ...
};

struct TurnResult {
    enum class Outcome { full_turn, timed_out, interrupted, sensor_silent };
    Outcome outcome = Outcome::timed_out;
    int signal = 0;                                  // interrupted: which
    std::vector<calibration::PlanePoint> points;     // the horizontal field of every sample
    calibration::TurnCoverage coverage;              // around the running fit's centre, once it is a circle
    double scatter_percent = 0.0;                    // the running fit's rms about it, % of its radius
    double seconds = 0.0;                            // wall clock
};

// How far round counts as a full turn: a little more than 360 deg, so that the circle closes
// even while the running fit's centre still moves a little.
inline constexpr double kFullTurnDeg = 365.0;

TurnResult turn_in_place(runtime::Bus& bus, const FieldRecorder& recorder, const TurnSettings& settings);

// Publishes power 0 on both sides for `duration`, at the settings' period, so that motors
// stop whether or not an earlier message was lost (drive_control.hpp's brake(), stamped with
// the recorder's newest sample).
void brake(runtime::Bus& bus, const FieldRecorder& recorder, const TurnSettings& settings,
           std::chrono::milliseconds duration);

}  // namespace diddy::ctl
