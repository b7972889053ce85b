#pragma once
// How diddy-ctl calibrate shows a magnetometer's fit: aligned text for people, JSON for
// scripts, and the `fit` table of the calibration file (when, how, how good).

#include "fit_verdict.hpp"
#include "magnetometer_calibration.hpp"
#include "magnetometer_fit.hpp"

#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include <ostream>
#include <string>

namespace diddy::ctl {

struct FitReport {
    std::string sensor;
    calibration::MagnetometerFit fit;
    calibration::FitVerdict verdict;
    calibration::MagnetometerCalibration result;  // what goes into the file: the fit, z kept
    bool soft_iron_asked = true;                 // not --hard-iron-only
};

void print_fit(std::ostream& out, const FitReport& report);
nlohmann::json fit_json(const FitReport& report);
// `command` is how it was made ("diddy-ctl calibrate magnetometer --power 30"); `forced`:
// written although poor (--force).
toml::table fit_provenance(const FitReport& report, const std::string& command, bool forced);

}  // namespace diddy::ctl
