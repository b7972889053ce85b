#pragma once
// One seeded run of the navigation, in-process and in lockstep: the simulator's true robot
// (simulator_logic), what the magnetometer and accelerometer components make of its raw
// samples (and, on a map with ultrasonic modules, the range component of its echoes), the
// pathfinder (pathfinder_logic) and the robot component's engine powers, each
// step waiting for the answer to the last as a lockstep host does, without the bus. The same
// code the components run, so a hundred seeds take seconds instead of an hour of hosts.
//
// Before the run the magnetometer is calibrated as a user does it (diddy-ctl calibrate
// magnetometer): the same robot (the same seed, so the same chip offsets and hard iron) turns
// in place a full turn and a circle fit of the horizontal field gives the offset.

#include "magnetometer_calibration.hpp"
#include "pathfinder.hpp"
#include "simulator_settings.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace diddy::navigation {

// The true robot moved without its wheels turning, as another robot's push moves it: the
// estimator is not told.
struct Shove {
    double at_s = 0.0;  // of sim time
    double dx_m = 0.0, dy_m = 0.0;
};

struct TrialSettings {
    simulator::SimulatorSettings simulator;
    pathfinder::PathfinderSettings pathfinder;
    std::vector<pathfinder::Waypoint> route;
    double max_seconds = 400.0;      // of sim time: a run that has not finished by then never arrived
    bool calibrate_magnetometer = true;
    int trajectory_every = 10;       // record every n-th step (0: none)
    std::optional<Shove> shove;
};

struct TrajectoryPoint {
    double t_s = 0.0;
    double true_x = 0.0, true_y = 0.0;
    double x = 0.0, y = 0.0;         // the estimate
    double xx = 0.0, xy = 0.0, yy = 0.0;  // its covariance, m^2 (0 for dead reckoning)
};

struct TrialResult {
    bool finished = false;           // the route was finished (every waypoint reached) and the robot stands
    bool declared = false;           // finished, and no arrival was uncertain
    double arrive_s = 0.0;           // sim time when the last waypoint was reached
    double true_x = 0.0, true_y = 0.0;      // where the robot stands at the end
    double estimate_x = 0.0, estimate_y = 0.0;
    double error_x = 0.0, error_y = 0.0;    // true final position - the last waypoint
    double error_m = 0.0;                   // its length
    bool within_margin = false;             // |error_x| and |error_y| within the destination margin
    std::vector<TrajectoryPoint> trajectory;
    double calibration_offset_x = 0.0, calibration_offset_y = 0.0;  // uT, what the calibration found
    int64_t contacts = 0;                   // the true robot's with a wall
    double max_estimate_error_m = 0.0;      // the estimate's furthest from the truth, at any step
    double max_error_after_shove_m = 0.0;   // the same, from 10 s after the shove on
    double driven_m = 0.0;                  // the true robot's path
    int64_t range_readings = 0;             // fed to the pathfinder
    pathfinder::RangeFixCounts range_fixes; // what it made of them (localisation against the map)
};

TrialResult run_trial(const TrialSettings& settings);

// diddy-ctl calibrate magnetometer, hard iron only: a full turn in place each way (so that the
// motors' field, opposite in the two turns, leaves no offset in it), a circle fit. What
// run_trial does first; a batch trial gives it to its magnetometer as offset_ut.
calibration::MagnetometerCalibration calibrate_magnetometer(const simulator::SimulatorSettings& settings);

}  // namespace diddy::navigation
