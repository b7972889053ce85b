#pragma once
// calibrate speed: drives the robot straight at one power for a while, brakes, waits
// until it stands, asks how far it drove (or takes --distance), and finds the speed at that
// power through the estimator's motor model (it accelerates at A to the speed v, holds it, and
// brakes at B: d = v*T - v^2/(2A) + v^2/(2B), T the time the power was on). Writes it into the
// pathfinder's [<pathfinder>.speed] table of the calibration file, merged with the points
// already there, and reloads the pathfinder (docs/calibration.md). In simulation it says what
// the simulator says it drove.
//
// It stops the robot component while it drives and publishes the engine power itself; it
// starts the robot again however it ends: done, failed, SIGINT, SIGTERM, SIGHUP.

#include "motion_file.hpp"

#include "bus.hpp"
#include "host_client.hpp"

#include <optional>
#include <string>

namespace diddy::ctl {

struct SpeedRequest : MotionRequest {
    int power_percent = 100;             // --power: both sides, 1 to 100
    double seconds = 10.0;               // --seconds: how long the power is on, diddy-ctl's clock
    std::optional<std::string> distance; // --distance: metres, as given (checked here); none: asked on stdin
    double acceleration_mps2 = 0.01;     // --acceleration-mps2: the estimator's A
    double braking_mps2 = 0.04;          // --braking-mps2: the estimator's B
    std::string accelerometer;           // --accelerometer: whose x says the robot stands ("" = the one from accelerometer.so)
};

// The metres in `text` ("1.25", " 1.25 m"): nullopt when it is not a positive finite number.
std::optional<double> parse_distance(const std::string& text);

// Exit codes as in main.cpp: 0 written (or shown, with --dry-run), 1 refused or failed (no
// robot component, the file, a distance no speed explains or not a positive number, a host's
// refusal, interrupted), 2 a --distance that is not a positive number, 3 no answer in time (no host).
int run_calibrate_speed(runtime::Bus& bus, host_client::HostClient& client, const SpeedRequest& request);

}  // namespace diddy::ctl
