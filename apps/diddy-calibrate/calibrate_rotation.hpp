#pragma once
// calibrate rotation: turns the robot in place at each power, left (-P, +P) and then
// right (+P, -P), fits the rotation rate to the magnetometer's bearings (unwrapped, the
// least-squares slope over their utime, after a settle time at the start of each turn), and
// writes the mean of both directions into the pathfinder's [<pathfinder>.rotation] table of the
// calibration file, merged with the points already there; then reloads the pathfinder so that
// its estimator reads it (docs/calibration.md).
//
// It stops the robot component while it drives and publishes the engine power itself; it
// starts the robot again however it ends: done, failed, SIGINT, SIGTERM, SIGHUP.

#include "motion_file.hpp"

#include "bus.hpp"
#include "host_client.hpp"

#include <string>
#include <vector>

namespace diddy::ctl {

struct RotationRequest : MotionRequest {
    std::vector<int> powers{50, 100};    // --powers: percent per side, each 1 to 100
    double seconds_per_power = 8.0;      // --seconds-per-power: how long each turn lasts (each direction), diddy-ctl's clock
    double settle_seconds = 1.0;         // --settle-seconds: left out at the start of each turn, the robot's clock
    std::string magnetometer;            // --magnetometer: whose bearings ("" = the one from magnetometer.so)
};

// Exit codes as in main.cpp: 0 written (or shown, with --dry-run), 1 refused or failed (no
// robot or magnetometer component, the file, a turn that did not turn or turned the wrong way,
// a host's refusal, interrupted), 3 no answer in time (no host, no bearings).
int run_calibrate_rotation(runtime::Bus& bus, host_client::HostClient& client, const RotationRequest& request);

}  // namespace diddy::ctl
