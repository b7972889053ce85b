// diddy-trace: the robot's run as CSV, one line per message, for plots and tests.
//
//   diddy-trace [--duration SECONDS] [--output FILE] [--robot NAME ... | --all-robots]   (Ctrl-C ends it)
//
// Columns (every line has all thirteen; a column a channel does not fill is empty):
//   channel          DIDDY_PHYSICAL_STATE (the pathfinder's estimate and decision),
//                    DIDDY_GROUND_TRUTH (the simulator's true pose), DIDDY_ENGINE_POWER (the robot's)
//   utime            the message's own: simulated time with sim time on, else the wall clock (µs)
//   x, y             m, world frame (x east, y north)            estimate, truth
//   bearing_deg      compass degrees, 0 north, 90 east            estimate, truth
//   velocity         m/s along the robot's heading                estimate, truth
//   movement_state   STOPPED, FORWARD, BREAKING, ROTATE_LEFT, ROTATE_RIGHT, REVERSE   estimate
//   has_destination  1 while the pathfinder has a route, else 0  estimate
//   dest_x, dest_y   m, where it is heading                       estimate (empty without a route)
//   left_power, right_power   percent, -100..100                  engine power
//   contacts         how often the true robot has run into something   truth
//   robot            with --robot or --all-robots only: whose line it is ("" for the robot with no
//                    name); the channel column stays the base name (DIDDY_GROUND_TRUTH, not .../r1)
// Numbers are printed with 17 significant digits, so equal runs give equal files.

#include "bus.hpp"
#include "command_line.hpp"
#include "lcm_url.hpp"
#include "termination_signals.hpp"

#include <diddy/channels.hpp>
#include <diddy/engine_power_t.hpp>
#include <diddy/ground_truth_t.hpp>
#include <diddy/movement_state_name.hpp>
#include <diddy/physical_state_t.hpp>
#include <diddy/robot_name.hpp>

#include <CLI/CLI.hpp>

#include <csignal>
#include <cstdio>
#include <iostream>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

using namespace diddy;

int main(int argc, char** argv) {
    CLI::App app{"diddy-trace: prints the robot's estimate, true pose and engine power as CSV, one line per "
                 "message; columns: channel,utime,x,y,bearing_deg,velocity,movement_state,has_destination,"
                 "dest_x,dest_y,left_power,right_power,contacts (docs/running-a-host.md explains them)"};
    double duration_s = 0.0;
    std::string output_path, lcm_url;
    app.add_option("--duration", duration_s, "seconds to record (default: until SIGINT or SIGTERM)");
    app.add_option("--output", output_path, "write to FILE instead of standard output");
    app.add_option("--lcm-url", lcm_url, "LCM URL (default: $LCM_DEFAULT_URL, else LCM's default)");
    std::vector<std::string> robots;
    bool all_robots = false;
    auto* robot_option =
        app.add_option("--robot", robots, "record this robot (repeat for more); adds a robot column")
            ->check([](const std::string& name) { return robot_name_problem(name); });
    app.add_flag("--all-robots", all_robots, "record every robot, named or not; adds a robot column")
        ->excludes(robot_option);
    if (auto exit_code = runtime::parse_command_line(app, argc, argv)) return *exit_code;
    const bool fleet = all_robots || !robots.empty();
    const std::set<std::string> wanted = robots.empty() ? std::set<std::string>{""}
                                                        : std::set<std::string>(robots.begin(), robots.end());

    FILE* out = stdout;
    if (!output_path.empty() && (out = std::fopen(output_path.c_str(), "w")) == nullptr) {
        std::cerr << "diddy-trace: cannot write " << output_path << "\n";
        return 1;
    }
    const sigset_t signals = runtime::block_termination_signals();

    std::unique_ptr<runtime::Bus> bus;
    try {
        bus = std::make_unique<runtime::Bus>(runtime::with_receive_buffer(lcm_url));  // it records every state
    } catch (const runtime::BusError& error) {
        std::cerr << "diddy-trace: " << error.what() << "\n";
        return 1;
    }
    std::mutex output;
    std::fprintf(out, "channel,utime,x,y,bearing_deg,velocity,movement_state,has_destination,dest_x,dest_y,"
                      "left_power,right_power,contacts%s\n", fleet ? ",robot" : "");
    // Whose line it is: the robot of its channel, when it is one of those recorded.
    auto recorded = [&](const std::string& from, const char* base) -> std::optional<std::string> {
        std::optional<std::string> robot = channel::robot_of(from, base);
        if (!robot || (!all_robots && wanted.count(*robot) == 0)) return std::nullopt;
        return robot;
    };
    auto end_line = [&](const std::string& robot) {
        if (fleet) std::fprintf(out, ",%s", robot.c_str());
        std::fputc('\n', out);
    };
    bus->subscribe_family<physical_state_t>(channel::physical_state, [&](const std::string& from,
                                                                         const physical_state_t& state) {
        const auto robot = recorded(from, channel::physical_state);
        if (!robot) return;
        std::lock_guard lock(output);
        std::fprintf(out, "%s,%lld,%.17g,%.17g,%.17g,%.17g,%s,%d,", channel::physical_state,
                     static_cast<long long>(state.utime), state.x, state.y, state.bearing_deg, state.velocity,
                     movement_state_name(state.movement_state), state.has_destination ? 1 : 0);
        if (state.has_destination) {
            std::fprintf(out, "%.17g,%.17g,,,", state.dest_x, state.dest_y);
        } else {
            std::fprintf(out, ",,,,");
        }
        end_line(*robot);
    });
    bus->subscribe_family<ground_truth_t>(channel::ground_truth, [&](const std::string& from,
                                                                     const ground_truth_t& truth) {
        const auto robot = recorded(from, channel::ground_truth);
        if (!robot) return;
        std::lock_guard lock(output);
        std::fprintf(out, "%s,%lld,%.17g,%.17g,%.17g,%.17g,,,,,,,%lld", channel::ground_truth,
                     static_cast<long long>(truth.utime), truth.x, truth.y, truth.bearing_deg, truth.velocity,
                     static_cast<long long>(truth.contacts));
        end_line(*robot);
    });
    bus->subscribe_family<engine_power_t>(channel::engine_power, [&](const std::string& from,
                                                                     const engine_power_t& power) {
        const auto robot = recorded(from, channel::engine_power);
        if (!robot) return;
        std::lock_guard lock(output);
        std::fprintf(out, "%s,%lld,,,,,,,,,%d,%d,", channel::engine_power, static_cast<long long>(power.utime),
                     power.left, power.right);
        end_line(*robot);
    });
    bus->start();

    if (duration_s > 0) {
        timespec timeout{static_cast<time_t>(duration_s),
                         static_cast<long>((duration_s - static_cast<time_t>(duration_s)) * 1e9)};
        sigtimedwait(&signals, nullptr, &timeout);
    } else {
        runtime::wait_for_termination(signals);
    }
    bus->stop();
    std::fflush(out);
    if (out != stdout) std::fclose(out);
    return 0;
}
