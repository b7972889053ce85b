#include "magnetometer_fit.hpp"

#include <algorithm>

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

}  // namespace diddy::calibration
