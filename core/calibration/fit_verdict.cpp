#include "fit_verdict.hpp"

#include <fmt/format.h>

namespace diddy::calibration {

FitVerdict judge_fit(const MagnetometerFit& fit, const FitLimits& limits) {
    FitVerdict verdict;
    auto& problems = verdict.problems;
    if (fit.samples < limits.min_samples) {
        problems.push_back(fmt::format("only {} samples (at least {}): turn slower (a lower --power), or check that "
                                       "the sensor publishes at its rate",
                                       fit.samples, limits.min_samples));
    }
    if (fit.coverage.swept_deg < limits.min_swept_deg || fit.coverage.largest_gap_deg > limits.max_gap_deg) {
        problems.push_back(fmt::format("the samples cover {:.0f} deg of the turn with a gap of {:.0f} deg (a full "
                                       "turn, gaps up to {:.0f} deg): let it turn a whole circle (a longer --seconds)",
                                       fit.coverage.swept_deg, fit.coverage.largest_gap_deg, limits.max_gap_deg));
    }
    if (fit.rms_percent() > limits.max_rms_percent) {
        problems.push_back(fmt::format("the samples scatter {:.2f} uT ({:.1f} % of the radius, at most {:.0f} %) "
                                       "about the fit: turn on a level floor, away from steel, cables and magnets, "
                                       "with the sensor firmly mounted",
                                       fit.rms, fit.rms_percent(), limits.max_rms_percent));
    }
    if (fit.radius < limits.min_radius_ut) {
        problems.push_back(fmt::format("the horizontal field is only {:.2f} uT (at least {:.0f}): is the sensor "
                                       "level, and its axes x forward, y left?",
                                       fit.radius, limits.min_radius_ut));
    }
    if (fit.radius > limits.max_radius_ut) {
        problems.push_back(fmt::format("the horizontal field is {:.1f} uT, more than the Earth's anywhere (at most "
                                       "{:.0f}): a magnet or a current-carrying cable near the sensor",
                                       fit.radius, limits.max_radius_ut));
    }
    if (fit.axis_ratio() > limits.max_axis_ratio) {
        problems.push_back(fmt::format("the field is an ellipse {:.2f} times longer than wide (at most {:.1f}): "
                                       "strong soft iron; mount the sensor further from steel and the motors",
                                       fit.axis_ratio(), limits.max_axis_ratio));
    }
    verdict.good = problems.empty();
    return verdict;
}

}  // namespace diddy::calibration
