#pragma once
// A magnetometer's calibration from one turn on the flat: the hard-iron offset (the centre of
// the horizontal field's circle) and, with soft iron, a scale per axis (an ellipse back to a
// circle), with what says how good it is. The vertical offset cannot be found from a flat
// turn (z hardly changes); the caller keeps the one it had.

#include "circle_fit.hpp"
#include "ellipse_fit.hpp"
#include "plane_point.hpp"
#include "turn_coverage.hpp"

#include <cstddef>
#include <optional>
#include <span>

namespace diddy::calibration {

struct MagnetometerFit {
    std::size_t samples = 0;
    CircleFit circle;                   // hard iron only
    std::optional<EllipseFit> ellipse;  // hard and soft iron; nullopt when no ellipse fits
    bool soft_iron = false;             // the result below is the ellipse's (else the circle's)
    // The result: what the magnetometer subtracts, then multiplies by.
    double offset_x = 0.0;  // uT
    double offset_y = 0.0;  // uT
    double scale_x = 1.0;
    double scale_y = 1.0;
    double radius = 0.0;    // uT: the horizontal field's strength once corrected
    double rms = 0.0;       // uT: how far the corrected samples lie from that circle
    TurnCoverage coverage;  // around the result's centre

    double rms_percent() const { return radius > 0.0 ? 100.0 * rms / radius : 100.0; }
    // The longer semi-axis over the shorter: 1 for a circle (and without soft iron).
    double axis_ratio() const;
};

// The fit of the points: with `soft_iron`, the ellipse's offset and scale when an ellipse fits,
// else the circle's offset and a scale of 1. nullopt when not even a circle fits.
std::optional<MagnetometerFit> fit_magnetometer(std::span<const PlanePoint> points, bool soft_iron);

}  // namespace diddy::calibration
