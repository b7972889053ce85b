#pragma once
// calibrate magnetometer: turns the robot in place a full turn counter-clockwise,
// brakes, and a full turn clockwise at the same power; fits the magnetometer's hard-iron
// offset (and soft-iron scale) to the horizontal field of both turns' samples together, in
// which the motors' field (opposite in the two turns) cancels; shows how good the fit is, each
// turn's own centre and the motors' field they differ by; writes the fit into the calibration
// file and reloads the magnetometer so that it takes effect (docs/calibration.md). --one-way
// turns counter-clockwise only, as before: its offset holds that turn's motors' field.
//
// While it turns the robot it stops the robot component (which would otherwise publish
// DIDDY_ENGINE_POWER for every physical state and fight it) and publishes the engine power
// itself; it starts the robot again however it ends: done, failed, SIGINT, SIGTERM, SIGHUP.

#include "bus.hpp"
#include "host_client.hpp"

#include <chrono>
#include <csignal>
#include <string>

namespace diddy::ctl {

struct CalibrateRequest {
    std::string sensor;                  // --sensor: the raw sensor ("" = the only one heard)
    std::string robot;                   // --robot: the instance to stop ("" = the one from robot.so)
    std::string magnetometer;            // --magnetometer: the instance, and its table ("" = the one from magnetometer.so)
    std::string host;                    // --host: look only there
    std::string file = "calibration.toml";
    int power_percent = 30;
    double seconds = 120.0;              // to make each full turn
    bool one_way = false;                // one turn, counter-clockwise: the motors' field stays in the offset
    bool dry_run = false;                // fit and show, write nothing, reload nothing
    bool force = false;                  // write a poor fit too
    bool hard_iron_only = false;         // no soft-iron scale
    bool json = false;
    std::chrono::milliseconds timeout{3000};  // --timeout: for hosts' answers and the first samples
    sigset_t signals{};                  // blocked before the bus started; end the turn
    std::string command_line;            // for the file: how it was made
};

// Exit codes as in main.cpp: 0 written (or shown, with --dry-run), 1 refused or failed (no
// robot, wrong sensor, a poor fit, the file, a host's refusal, interrupted), 3 no answer in
// time (no host, no samples, a turn not full within --seconds, the sensor silent).
int run_calibrate_magnetometer(runtime::Bus& bus, host_client::HostClient& client, const CalibrateRequest& request);

}  // namespace diddy::ctl
