#include "calibrate_cli.hpp"

#include "program_name.hpp"
#include "termination_signals.hpp"

#include <iostream>

namespace diddy::ctl {

const char* const kCalibrateExitCodes =
    "Exit codes: 0 done (or shown, with --dry-run); 1 refused by a host or a pathfinder (the reason is printed),\n"
    "a poor fit, a file it cannot write, an interruption, a turn that did not turn, a distance no speed explains;\n"
    "2 bad usage; 3 nobody answered within --timeout, no samples or bearings in time, no full turn in time.";

CalibrateCommands::CalibrateCommands(CLI::App& parent) {
    magnetometer_ = parent.add_subcommand(
        "magnetometer", "turn the robot slowly in place a full turn counter-clockwise and one clockwise, fit the "
                        "magnetometer's hard-iron offsets (and soft-iron scale) to both turns together, so that the "
                        "motors' field cancels, show the fit, write it into the calibration file and reload the "
                        "magnetometer");
    magnetometer_->add_option("--sensor", magnetometer_request_.sensor,
                                       "the raw sensor on DIDDY_RAW_MAG (default: the only one publishing)");
    magnetometer_->add_option("--power", magnetometer_request_.power_percent,
                                       "percent per side while turning: left -P, right +P, then left +P, right -P")
        ->check(CLI::Range(1, 100))
        ->capture_default_str();
    magnetometer_->add_option("--seconds", magnetometer_request_.seconds,
                                       "how long each full turn may take")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    magnetometer_->add_option("--file", magnetometer_request_.file,
                                       "the calibration file: the magnetometer's calibration_file, as diddy-host "
                                       "resolves it (relative to its working directory)")
        ->capture_default_str();
    magnetometer_->add_option("--robot", magnetometer_request_.robot,
                                       "the robot instance to stop while turning (default: the one loaded from robot.so)");
    magnetometer_->add_option("--magnetometer", magnetometer_request_.magnetometer,
                                       "the magnetometer instance: its table in the file, and what is reloaded "
                                       "(default: the one loaded from magnetometer.so)");
    magnetometer_->add_flag("--dry-run", magnetometer_request_.dry_run,
                                     "turn and show the fit; write nothing, reload nothing");
    magnetometer_->add_flag("--force", magnetometer_request_.force, "write the fit even when it is poor");
    magnetometer_->add_flag("--hard-iron-only", magnetometer_request_.hard_iron_only,
                                     "fit offsets only: the soft-iron scale stays 1");
    magnetometer_->add_flag("--one-way", magnetometer_request_.one_way,
                                     "turn counter-clockwise only: half the time, but the offset then holds the field "
                                     "the motors make in that turn, and the compass is off by it when the robot stands "
                                     "or drives");
    rotation_ = parent.add_subcommand(
        "rotation", "turn the robot in place left and right at each power, fit the rotation rate to the "
                    "magnetometer's bearings, write it into the calibration file for the pathfinder's estimator and "
                    "reload the pathfinder");
    rotation_->add_option("--powers", rotation_request_.powers, "percent per side, comma-separated: 50,100")
        ->delimiter(',')
        ->check(CLI::Range(1, 100))
        ->capture_default_str();
    rotation_->add_option("--seconds-per-power", rotation_request_.seconds_per_power,
                                   "how long each turn lasts: left, then right, at every power")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    rotation_->add_option("--settle-seconds", rotation_request_.settle_seconds,
                                   "left out of the fit at the start of each turn (the motors' ramp), by the "
                                   "measurements' clock")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    rotation_->add_option("--magnetometer", rotation_request_.magnetometer,
                                   "the magnetometer instance whose bearings measure the turn (default: the one loaded "
                                   "from magnetometer.so)");

    speed_ = parent.add_subcommand(
        "speed", "drive the robot straight at one power, ask how far it drove, find the speed through the "
                 "estimator's model, write it into the calibration file and reload the pathfinder");
    speed_->add_option("--power", speed_request_.power_percent, "percent on both sides")
        ->check(CLI::Range(1, 100))
        ->capture_default_str();
    speed_->add_option("--seconds", speed_request_.seconds, "how long the power is on")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    speed_->add_option("--distance", speed_request_.distance,
                                "metres it drove, measured after the drive; without it, asked on standard input");
    speed_->add_option("--acceleration-mps2", speed_request_.acceleration_mps2,
                                "the estimator's acceleration up to the speed")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    speed_->add_option("--braking-mps2", speed_request_.braking_mps2,
                                "the estimator's braking, a magnitude")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    speed_->add_option("--accelerometer", speed_request_.accelerometer,
                                "the accelerometer instance that tells when the robot stands (default: the one loaded "
                                "from accelerometer.so; none: a fixed wait)");

    // What both motion calibrations share.
    for (auto [command, request] : {std::pair<CLI::App*, MotionRequest*>{rotation_, &rotation_request_},
                                    std::pair<CLI::App*, MotionRequest*>{speed_, &speed_request_}}) {
        command->add_option("--file", request->file,
                            "the calibration file: the pathfinder's calibration_file, as diddy-host resolves it "
                            "(relative to its working directory)")
            ->capture_default_str();
        command->add_option("--pathfinder", request->pathfinder,
                            "the pathfinder instance: its table in the file, and what is reloaded (default: the one "
                            "loaded from pathfinder.so)");
        command->add_option("--robot", request->robot,
                            "the robot instance to stop while driving (default: the one loaded from robot.so)");
        command->add_flag("--dry-run", request->dry_run, "measure and show; write nothing, reload nothing");
    }

}

bool CalibrateCommands::parsed() const { return magnetometer_->parsed() || rotation_->parsed() || speed_->parsed(); }

void CalibrateCommands::block_termination_signals() {
    magnetometer_request_.signals = runtime::block_termination_signals(SIGHUP);
    rotation_request_.signals = speed_request_.signals = magnetometer_request_.signals;
}

int CalibrateCommands::run(runtime::Bus& bus, host_client::HostClient& client, const CalibrateContext& context) {
    set_program_name(context.program);
    if (!context.robot.empty()) {
        std::cerr << context.program << ": calibrate drives the robot with no name only; calibrate robot "
                  << context.robot << " on a bus of its own (a host with no [host] robot, its own --lcm-url), "
                  << "then copy the calibration file to where its instances read it\n";
        return 2;
    }
    if (magnetometer_->parsed()) {
        magnetometer_request_.host = context.host;
        magnetometer_request_.json = context.json;
        magnetometer_request_.timeout = context.timeout;
        magnetometer_request_.command_line = context.command_line;
        return run_calibrate_magnetometer(bus, client, magnetometer_request_);
    }
    for (MotionRequest* request : {static_cast<MotionRequest*>(&rotation_request_), static_cast<MotionRequest*>(&speed_request_)}) {
        request->host = context.host;
        request->json = context.json;
        request->timeout = context.timeout;
        request->command_line = context.command_line;
    }
    return rotation_->parsed() ? run_calibrate_rotation(bus, client, rotation_request_)
                               : run_calibrate_speed(bus, client, speed_request_);
}

}  // namespace diddy::ctl
