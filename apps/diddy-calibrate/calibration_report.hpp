#pragma once
// How calibrate shows a magnetometer's fit: aligned text for people, JSON for
// scripts, and the `fit` table of the calibration file (when, how, how good).

#include "fit_verdict.hpp"
#include "magnetometer_calibration.hpp"
#include "magnetometer_fit.hpp"

#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include <array>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace diddy::ctl {

// One turn's own fit: its centre is the hard iron plus the motors' field of that turn.
struct TurnFit {
    std::string direction;       // "counter-clockwise", "clockwise"
    int left_percent = 0;        // the engine power it turned with
    int right_percent = 0;
    std::size_t samples = 0;
    double seconds = 0.0;        // wall clock
    double swept_deg = 0.0;      // around its own centre
    double offset_x = 0.0;       // uT: its own centre
    double offset_y = 0.0;
    double rms_ut = 0.0;         // about its own circle (or ellipse)
};

struct FitReport {
    std::string sensor;
    calibration::MagnetometerFit fit;             // of every turn's samples together
    calibration::FitVerdict verdict;
    calibration::MagnetometerCalibration result;  // what goes into the file: the fit, z kept
    bool soft_iron_asked = true;                 // not --hard-iron-only
    int power_percent = 30;
    std::vector<TurnFit> turns;                  // in the order turned: one with --one-way, else both ways
    // A turn each way: half the counter-clockwise turn's centre minus the clockwise turn's, the
    // motors' field at power_percent while turning counter-clockwise (clockwise: the opposite).
    // nullopt with --one-way: not measured, and the offset holds that turn's.
    std::optional<std::array<double, 2>> motor_field_ut;
    // A turn each way: the samples' rms about their own turn's fit. About the common fit the
    // motors' field adds a scatter of its own (its size over sqrt 2), which is measured, not
    // noise: the verdict judges this one.
    std::optional<double> turns_rms_ut;
};

// The motors' field and the turns' scatter from the two turns' own fits (counter-clockwise
// first), into `report`.
void add_motor_field(FitReport& report);

void print_fit(std::ostream& out, const FitReport& report);
nlohmann::json fit_json(const FitReport& report);
// `command` is how it was made ("diddy-ctl calibrate magnetometer --power 30"); `forced`:
// written although poor (--force).
toml::table fit_provenance(const FitReport& report, const std::string& command, bool forced);

}  // namespace diddy::ctl
