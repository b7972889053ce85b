#pragma once
// Synthetic horizontal field samples: what a magnetometer with a hard-iron offset (the
// centre), a gain per axis (the semi-axes) and noise gives over part or all of a turn.

#include "plane_point.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace diddy::calibration::testing {

struct Turn {
    double centre_x = 12.0;   // uT: the hard-iron offset the tests use, as the e2e test's simulator
    double centre_y = -7.0;
    double semi_axis_x = 13.5;  // uT: the simulator's horizontal field
    double semi_axis_y = 13.5;
    double from_deg = 0.0;
    double to_deg = 360.0;      // exclusive for a full turn: no sample twice
    std::size_t samples = 360;
    double noise_ut = 0.0;      // standard deviation, per axis
    unsigned seed = 1;
};

inline std::vector<PlanePoint> samples_of(const Turn& turn) {
    std::mt19937 generator(turn.seed);
    std::normal_distribution<double> noise(0.0, turn.noise_ut > 0.0 ? turn.noise_ut : 1.0);
    const double scale = turn.noise_ut > 0.0 ? 1.0 : 0.0;
    std::vector<PlanePoint> points;
    for (std::size_t i = 0; i < turn.samples; ++i) {
        const double degrees = turn.from_deg + (turn.to_deg - turn.from_deg) * static_cast<double>(i) / turn.samples;
        const double angle = degrees * std::numbers::pi / 180.0;
        const double x = turn.centre_x + turn.semi_axis_x * std::cos(angle) + scale * noise(generator);
        const double y = turn.centre_y + turn.semi_axis_y * std::sin(angle) + scale * noise(generator);
        points.push_back({x, y});
    }
    return points;
}

}  // namespace diddy::calibration::testing
