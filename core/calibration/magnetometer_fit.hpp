#pragma once
// A magnetometer's calibration from turns on the flat: the hard-iron offset (the centre of
// the horizontal field's circle) and, with soft iron, a scale per axis (an ellipse back to a
// circle), with what says how good it is. The vertical offset cannot be found from a flat
// turn (z hardly changes); the caller keeps the one it had.
//
// One turn's centre also holds the field the motors make while it turns (in proportion to
// their current, fixed in the body frame: it moves the circle, not its shape). A full turn
// each way at the same power makes opposite fields, so the fit of both turns' samples
// together holds none: fit_magnetometer_turns().

#include "circle_fit.hpp"
#include "ellipse_fit.hpp"
#include "plane_point.hpp"
#include "turn_coverage.hpp"

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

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

// The fit of several turns' samples together: a full turn counter-clockwise and one clockwise
// at the same power, whose motors' fields are opposite and cancel in the common centre. Of
// each turn only its first full revolution around its own centre is fitted (the few degrees
// beyond it would count a sector twice, and weigh that turn's field there more than the other
// turn's), and as many samples of each, evenly spread over it (a turn slower one way has more
// samples per degree, and would weigh its field more all round). The coverage is the worst
// turn's around the common centre, all its samples: the least any one sweeps, the widest gap
// any one leaves (each turn must cover the circle for the fields to cancel all round; the
// samples of all the turns together sweep about 0 deg). `samples` counts those fitted. nullopt
// when not even a circle fits them; a turn without samples sweeps 0 deg with a gap of 360.
std::optional<MagnetometerFit> fit_magnetometer_turns(std::span<const std::vector<PlanePoint>> turns, bool soft_iron);

}  // namespace diddy::calibration
