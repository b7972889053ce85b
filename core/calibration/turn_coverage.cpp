#include "turn_coverage.hpp"

#include <diddy/bearing.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace diddy::calibration {

TurnCoverage turn_coverage(std::span<const PlanePoint> points, PlanePoint centre) {
    constexpr double degrees = 180.0 / std::numbers::pi;
    std::vector<double> angles;
    angles.reserve(points.size());
    for (const auto& point : points) {
        angles.push_back(std::atan2(point.y - centre.y, point.x - centre.x) * degrees);
    }
    TurnCoverage coverage;
    TurnedAngle swept;
    for (const double angle : angles) swept.add(angle);
    coverage.swept_deg = std::abs(swept.turned_deg());
    if (angles.size() < 2) return coverage;
    std::sort(angles.begin(), angles.end());
    double gap = angles.front() + 360.0 - angles.back();  // across -180/180
    for (std::size_t i = 1; i < angles.size(); ++i) gap = std::max(gap, angles[i] - angles[i - 1]);
    coverage.largest_gap_deg = gap;
    return coverage;
}

std::size_t samples_to_sweep(std::span<const PlanePoint> points, PlanePoint centre, double degrees) {
    constexpr double to_degrees = 180.0 / std::numbers::pi;
    TurnedAngle swept;
    for (std::size_t i = 0; i < points.size(); ++i) {
        swept.add(std::atan2(points[i].y - centre.y, points[i].x - centre.x) * to_degrees);
        if (std::abs(swept.turned_deg()) >= degrees) return i + 1;
    }
    return points.size();
}

}  // namespace diddy::calibration
