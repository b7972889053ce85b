#include "global_options.hpp"

#include "lcm_url.hpp"

#include <diddy/robot_name.hpp>

#include <iostream>

namespace diddy::ctl {

void add_global_options(CLI::App& app, GlobalOptions& options) {
    app.add_option("--host", options.host, "address one host by name (default: whichever host has the component)");
    app.add_option("--timeout", options.timeout_s, "seconds to wait for an answer")->capture_default_str();
    app.add_flag("--json", options.json, "print JSON, for scripts");
    app.add_option("--lcm-url", options.lcm_url, "LCM URL (default: $LCM_DEFAULT_URL, else LCM's default)");
    app.add_option("--robot", options.robot,
                   "the robot to command and watch, by name (its channels end in /NAME); default: the robot with "
                   "no name")
        ->envname("DIDDY_ROBOT")
        ->check([](const std::string& name) { return robot_name_problem(name); });
}

std::chrono::milliseconds timeout_of(const GlobalOptions& options) {
    return std::chrono::milliseconds(static_cast<int64_t>(options.timeout_s * 1000));
}

std::unique_ptr<runtime::Bus> open_bus(const GlobalOptions& options, const std::string& program) {
    try {
        // Its replies share the socket with all the bus carries (a lockstep run: thousands a second).
        return std::make_unique<runtime::Bus>(runtime::with_receive_buffer(options.lcm_url));
    } catch (const runtime::BusError& error) {
        std::cerr << program << ": " << error.what() << "\n";
        return nullptr;
    }
}

std::string command_line_of(const std::string& program, int argc, char** argv) {
    std::string line = program;
    for (int i = 1; i < argc; ++i) line += std::string(" ") + argv[i];
    return line;
}

}  // namespace diddy::ctl
