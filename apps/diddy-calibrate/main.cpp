// diddy-calibrate: calibrates a robot by moving it: the magnetometer's offsets, and the
// pathfinder's rotation rate and speed (docs/calibration.md). The same procedures, arguments,
// output and exit codes as `diddy-ctl calibrate`, which runs them from the same library
// (calibrate_cli.hpp); this program is for a robot's calibration alone, beside diddy-ctl.
//
//   diddy-calibrate [--host NAME] [--timeout S] [--json] [--lcm-url URL] COMMAND [OPTIONS]
//   diddy-calibrate magnetometer [--sensor NAME] [--power P] [--seconds S] [--file PATH]
//                                [--robot NAME] [--magnetometer NAME] [--dry-run] [--force] [--hard-iron-only]
//                                [--one-way]
//                                turns the robot in place a full turn each way, fits the magnetometer's
//                                offsets, writes them into the calibration file and reloads it
//   diddy-calibrate rotation [--powers 50,100] [--seconds-per-power S] [--settle-seconds S]
//                                [--magnetometer NAME] [--pathfinder NAME] [--robot NAME] [--file PATH] [--dry-run]
//                                turns in place left and right at each power, fits the rotation rate to
//                                the bearings, writes it for the pathfinder's estimator and reloads it
//   diddy-calibrate speed [--power P] [--seconds S] [--distance M] [--acceleration-mps2 A]
//                                [--braking-mps2 B] [--accelerometer NAME] [--pathfinder NAME] [--robot NAME]
//                                [--file PATH] [--dry-run]
//                                drives straight, asks how far it went, writes the speed for the
//                                pathfinder's estimator and reloads it
//
// Exit codes (kCalibrateExitCodes, in --help): 0 done, 1 refused or failed (a poor fit, a file
// it cannot write, an interruption, ...), 2 bad usage, 3 no answer, no samples or no full turn
// in time.

#include "calibrate_cli.hpp"
#include "exit_codes.hpp"
#include "global_options.hpp"

#include "command_line.hpp"
#include "host_client.hpp"

#include <CLI/CLI.hpp>

using namespace diddy;

int main(int argc, char** argv) {
    CLI::App app{"diddy-calibrate: calibrates the robot by moving it, then writes the calibration file and reloads "
                 "what reads it (docs/calibration.md); the same as `diddy-ctl calibrate`"};
    app.require_subcommand(1);
    app.footer(ctl::kCalibrateExitCodes);
    ctl::GlobalOptions options;
    ctl::add_global_options(app, options);
    ctl::CalibrateCommands calibrations(app);

    if (auto exit_code = runtime::parse_command_line(app, argc, argv)) return *exit_code;
    calibrations.block_termination_signals();  // before the bus's threads start
    const std::string program = "diddy-calibrate";
    auto bus = ctl::open_bus(options, program);
    if (!bus) return ctl::kNoAnswer;
    host_client::HostClient client(*bus);
    bus->start();
    return calibrations.run(*bus, client,
                            {program, options.host, options.json, ctl::timeout_of(options),
                             ctl::command_line_of(program, argc, argv), options.robot});
}
