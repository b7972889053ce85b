#pragma once
// A magnetometer's table in the calibration file:
//
//   [magnetometer]                      the instance's name
//   offset_ut = [12.003, -6.998, 0.0]   hard iron, subtracted from the field (body frame), uT
//   scale = [1.0012, 0.9988, 1.0]       soft iron, multiplies the field after (optional, 1)
//
//   [magnetometer.fit]                  how it was found: read for `sensor` only
//   sensor = "sim_mag"                  the raw sensor it was made with
//   made = 2026-12-03T14:02:11Z ...
//
// The magnetometer component reads it; diddy-ctl calibrate magnetometer writes it (and reads
// it first, for the z offset a flat turn cannot find).

#include "plane_point.hpp"

#include <toml++/toml.h>

#include <array>
#include <filesystem>
#include <optional>
#include <string>

namespace diddy::calibration {

struct MagnetometerCalibration {
    std::array<double, 3> offset_ut{0.0, 0.0, 0.0};
    std::array<double, 3> scale{1.0, 1.0, 1.0};
    std::string sensor;  // from fit.sensor: the raw sensor it was made with; "" when not said
};

// The horizontal field with the calibration applied, (field - offset) * scale: what the
// magnetometer takes the bearing of, atan2(y, x).
PlanePoint calibrated_horizontal(const MagnetometerCalibration& calibration, double x_ut, double y_ut);

// The scale a calibration may hold: beyond it the fit went wrong, not the iron.
inline constexpr double kMinScale = 0.2;
inline constexpr double kMaxScale = 5.0;

// The table `instance` of a calibration file (`root`, read from `path`); nullopt when the file
// has none. Throws CalibrationFileError naming the path, the line and the fix when the table
// is not as above: a key of the wrong type, a number not finite or out of range, an unknown key.
std::optional<MagnetometerCalibration> magnetometer_calibration(const toml::table& root, const std::string& instance,
                                                                const std::filesystem::path& path);

// The table for `calibration`, with `fit` (when, how, how good; its `sensor` is set from the
// calibration's) under it. Numbers are rounded to what the sensor can tell (1 nT, 1e-4).
toml::table magnetometer_table(const MagnetometerCalibration& calibration, toml::table fit);

}  // namespace diddy::calibration
