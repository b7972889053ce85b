#pragma once
// The calibrations' command line, one for both programs that run them: `diddy-ctl calibrate
// magnetometer|rotation|speed ...` and `diddy-calibrate magnetometer|rotation|speed ...` take
// the same arguments, added as subcommands of whichever app the program gives, and run the
// same procedures with the same output and exit codes (docs/calibration.md).

#include "calibrate_magnetometer.hpp"
#include "calibrate_rotation.hpp"
#include "calibrate_speed.hpp"

#include "bus.hpp"
#include "host_client.hpp"

#include <CLI/CLI.hpp>

#include <chrono>
#include <string>

namespace diddy::ctl {

// What the calibrations take from the program around them.
struct CalibrateContext {
    std::string program;       // "diddy-ctl" or "diddy-calibrate": what its messages begin with
    std::string host;          // --host: look only there
    bool json = false;         // --json
    std::chrono::milliseconds timeout{3000};  // --timeout: for hosts' answers and the first samples
    std::string command_line;  // as typed (command_line_of): the file records what made it
    std::string robot;         // --robot: refused for now, the calibrations drive the robot with no name
};

// The exit codes of the calibrations, for the program's --help.
extern const char* const kCalibrateExitCodes;

class CalibrateCommands {
public:
    // Adds magnetometer, rotation and speed to `parent`, with their options.
    explicit CalibrateCommands(CLI::App& parent);

    // Whether the command line named one of them.
    bool parsed() const;
    // After parsing and before the bus's threads start, so that every thread has them blocked:
    // the drive waits for SIGINT, SIGTERM and SIGHUP itself and starts the robot again, however
    // it is stopped.
    void block_termination_signals();
    // Runs the one parsed; its exit code.
    int run(runtime::Bus& bus, host_client::HostClient& client, const CalibrateContext& context);

private:
    CLI::App* magnetometer_ = nullptr;
    CLI::App* rotation_ = nullptr;
    CLI::App* speed_ = nullptr;
    CalibrateRequest magnetometer_request_;
    RotationRequest rotation_request_;
    SpeedRequest speed_request_;
};

}  // namespace diddy::ctl
