#pragma once
// The options every command of diddy-ctl takes before its name, and diddy-calibrate too
// (--host, --robot, --timeout, --json, --lcm-url), and the bus they open.

#include "bus.hpp"

#include <CLI/CLI.hpp>

#include <chrono>
#include <memory>
#include <string>

namespace diddy::ctl {

struct GlobalOptions {
    std::string host;       // --host: address one host by name
    double timeout_s = 3.0; // --timeout: seconds to wait for an answer
    bool json = false;      // --json: print JSON, for scripts
    std::string lcm_url;    // --lcm-url
    std::string robot;      // --robot (or $DIDDY_ROBOT): whose channels; "" for the robot with no name
};

void add_global_options(CLI::App& app, GlobalOptions& options);

std::chrono::milliseconds timeout_of(const GlobalOptions& options);

// The bus at --lcm-url, with a receive buffer for a busy bus; nullptr when LCM cannot be
// created, after saying why on standard error ("PROGRAM: ...").
std::unique_ptr<runtime::Bus> open_bus(const GlobalOptions& options, const std::string& program);

// The command line as typed, with the program's name first ("diddy-ctl calibrate speed
// --dry-run"): how a calibration file says what made it.
std::string command_line_of(const std::string& program, int argc, char** argv);

}  // namespace diddy::ctl
