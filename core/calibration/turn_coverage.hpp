#pragma once
// How much of a full turn the samples cover, seen from the field's centre (the fit's): the
// angle of each sample around it is the robot's heading, up to a constant.

#include "plane_point.hpp"

#include <cstddef>
#include <span>

namespace diddy::calibration {

struct TurnCoverage {
    // The net angle the samples turn through around the centre, in the order they came, in
    // degrees, whichever way (a full turn is 360). Noise back and forth cancels out.
    double swept_deg = 0.0;
    // The widest angle around the centre with no sample in it: 360 with fewer than 2 samples.
    double largest_gap_deg = 360.0;
};

TurnCoverage turn_coverage(std::span<const PlanePoint> points, PlanePoint centre);

// How many of the points, from the first, it takes to sweep `degrees` around the centre
// (net, whichever way, as swept_deg counts): all of them when they never do.
std::size_t samples_to_sweep(std::span<const PlanePoint> points, PlanePoint centre, double degrees);

}  // namespace diddy::calibration
