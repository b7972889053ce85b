#include "magnetometer_fit.hpp"

#include <algorithm>
#include <cstddef>
#include <limits>

namespace diddy::calibration {

double MagnetometerFit::axis_ratio() const {
    if (!soft_iron || !ellipse) return 1.0;
    const double longer = std::max(ellipse->semi_axis_x, ellipse->semi_axis_y);
    const double shorter = std::min(ellipse->semi_axis_x, ellipse->semi_axis_y);
    return longer / shorter;
}

std::optional<MagnetometerFit> fit_magnetometer(std::span<const PlanePoint> points, bool soft_iron) {
    const auto circle = fit_circle(points);
    if (!circle) return std::nullopt;
    MagnetometerFit fit;
    fit.samples = points.size();
    fit.circle = *circle;
    if (soft_iron) fit.ellipse = fit_axis_aligned_ellipse(points);
    fit.soft_iron = fit.ellipse.has_value();
    if (fit.soft_iron) {
        fit.offset_x = fit.ellipse->centre_x;
        fit.offset_y = fit.ellipse->centre_y;
        fit.scale_x = fit.ellipse->scale_x;
        fit.scale_y = fit.ellipse->scale_y;
        fit.radius = fit.ellipse->radius;
        fit.rms = fit.ellipse->rms;
    } else {
        fit.offset_x = circle->centre_x;
        fit.offset_y = circle->centre_y;
        fit.radius = circle->radius;
        fit.rms = circle->rms;
    }
    fit.coverage = turn_coverage(points, {fit.offset_x, fit.offset_y});
    return fit;
}

std::optional<MagnetometerFit> fit_magnetometer_turns(std::span<const std::vector<PlanePoint>> turns, bool soft_iron) {
    // Each turn's first full revolution around its own centre.
    std::vector<std::span<const PlanePoint>> revolutions;
    for (const auto& turn : turns) {
        std::size_t fitted = turn.size();
        if (const auto own = fit_magnetometer(turn, soft_iron)) {
            fitted = samples_to_sweep(turn, {own->offset_x, own->offset_y}, 360.0);
        }
        revolutions.emplace_back(turn.data(), fitted);
    }
    // As many of each, evenly spread over it: a turn slower one way has more samples per degree.
    std::size_t each = std::numeric_limits<std::size_t>::max();
    for (const auto& revolution : revolutions) {
        if (!revolution.empty()) each = std::min(each, revolution.size());
    }
    std::vector<PlanePoint> all;
    for (const auto& revolution : revolutions) {
        for (std::size_t k = 0; k < each && k < revolution.size(); ++k) {
            all.push_back(revolution[k * revolution.size() / each]);
        }
    }
    auto fit = fit_magnetometer(all, soft_iron);
    if (!fit) return fit;
    const PlanePoint centre{fit->offset_x, fit->offset_y};
    for (std::size_t i = 0; i < turns.size(); ++i) {
        const TurnCoverage coverage = turn_coverage(turns[i], centre);
        fit->coverage.swept_deg = i == 0 ? coverage.swept_deg : std::min(fit->coverage.swept_deg, coverage.swept_deg);
        fit->coverage.largest_gap_deg =
            i == 0 ? coverage.largest_gap_deg : std::max(fit->coverage.largest_gap_deg, coverage.largest_gap_deg);
    }
    return fit;
}

}  // namespace diddy::calibration
