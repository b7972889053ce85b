#pragma once
// The estimator's motor model, as measured on the robot: how fast it drives and how fast it
// turns in place at a given engine power. Its table in the calibration file is named after
// the pathfinder instance:
//
//   [pathfinder.speed]                  diddy-ctl calibrate speed: a straight drive, measured
//   power_percent = [50.0, 100.0]       the powers driven at, ascending, each in (0, 100]
//   mps = [0.041, 0.0793]               the speed each gave, m/s
//   [pathfinder.speed.fit]              how it was found (when, the command, the distances)
//
//   [pathfinder.rotation]               diddy-ctl calibrate rotation: turning in place, from the compass
//   power_percent = [100.0]
//   dps = [22.7]                        degrees per second, the mean of both directions
//   [pathfinder.rotation.fit]
//
// Either part may be missing (the estimator then uses its configured defaults for it).
// Between the calibrated powers the curve is linear, and through (0, 0) below the first;
// above the last it grows in proportion to the power.

#include <toml++/toml.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace diddy::calibration {

struct PowerCurve {
    std::vector<double> power_percent;  // ascending, each in (0, 100]
    std::vector<double> value;          // one per power, finite and > 0

    // The value at |power_percent| (0 at 0), signed like power_percent.
    double at(double power_percent) const;
};

struct MotionCalibration {
    std::optional<PowerCurve> speed_mps;
    std::optional<PowerCurve> rotation_dps;
};

// The motion tables of instance `instance` in a calibration file (`root`, read from `path`);
// nullopt when the file has neither. Throws CalibrationFileError naming the path, the line and
// the fix when a part is not as above: arrays of different lengths, a power out of range or not
// ascending, a value not finite or not positive, an unknown key.
std::optional<MotionCalibration> motion_calibration(const toml::table& root, const std::string& instance,
                                                    const std::filesystem::path& path);

// The table of one part (`speed` with key `mps`, `rotation` with key `dps`) for `curve`, with
// `fit` under it. Numbers are rounded to 1e-5 (the file keeps 6 significant digits of them).
toml::table motion_part_table(const PowerCurve& curve, const std::string& value_key, toml::table fit);

// `curve` with the point at `power_percent` set to `value` (replaced when that power is there,
// inserted in order when not).
PowerCurve with_point(PowerCurve curve, double power_percent, double value);

// The measurements behind the tables, for diddy-ctl calibrate rotation and speed (not read by
// the estimator).

// One bearing of the magnetometer, compass degrees, at its measurement's utime.
struct TimedBearing {
    int64_t utime = 0;
    double bearing_deg = 0.0;
};

struct RotationFit {
    double dps = 0.0;           // the slope, signed as the compass: clockwise (a right turn) positive
    double residual_deg = 0.0;  // RMS of the unwrapped bearings about the fitted line
    std::size_t bearings = 0;   // fitted
    double seconds = 0.0;       // from the first bearing fitted to the last, by their utime
    double turned_deg = 0.0;    // unwrapped, the last bearing minus the first
};

// The rotation rate of a turn in place: the bearings in utime order, unwrapped (each step from
// one to the next taken the short way round, so the turn must make less than 180 degrees between
// two bearings), and the least-squares slope of them over their utime. nullopt with fewer than 3
// bearings, or all at one utime.
std::optional<RotationFit> fit_rotation_rate(std::vector<TimedBearing> bearings);

// The estimator's model of a straight drive at one power: it accelerates at acceleration_mps2
// to its speed v, holds it, and when the power goes off brakes at braking_mps2 to a stand. In
// `seconds` of power it drives d = v*T - v^2/(2A) + v^2/(2B), so long as it reaches v in time
// (v <= A*T).
struct DriveModel {
    double acceleration_mps2 = 0.01;
    double braking_mps2 = 0.04;
};

// d for speed v, power on for `seconds` (v <= A*T).
double drive_distance(double speed_mps, double seconds, const DriveModel& model);
// The longest distance any speed explains: the robot still accelerating when the power goes
// off (v = A*T).
double longest_explained_distance(double seconds, const DriveModel& model);
// The speed v that drives `distance_m` with the power on for `seconds`: the root of the
// quadratic in (0, A*T]; nullopt when the distance is not positive or longer than
// longest_explained_distance (or the time, the acceleration or the braking is not positive).
std::optional<double> speed_for_distance(double distance_m, double seconds, const DriveModel& model);

}  // namespace diddy::calibration
