#pragma once
// Whether a magnetometer's fit is good enough to write, and if not what to do about it.

#include "magnetometer_fit.hpp"

#include <string>
#include <vector>

namespace diddy::calibration {

// The limits of a good fit (docs/calibration.md explains them).
struct FitLimits {
    double min_swept_deg = 355.0;       // a full turn, give or take the last samples
    double max_gap_deg = 15.0;          // no blind sector wider
    std::size_t min_samples = 36;       // one per 10 degrees
    double max_rms_percent = 5.0;       // scatter about the circle; about 3 degrees of bearing
    double min_radius_ut = 2.0;         // weaker: near a magnetic pole, or the sensor is not level
    double max_radius_ut = 80.0;        // stronger than the Earth's field anywhere: a magnet nearby
    double max_axis_ratio = 1.3;        // more soft iron than a scale per axis corrects well
};

struct FitVerdict {
    bool good = false;
    // One line per limit it misses: what is wrong, with the value, and what to do.
    std::vector<std::string> problems;
};

FitVerdict judge_fit(const MagnetometerFit& fit, const FitLimits& limits = {});

}  // namespace diddy::calibration
