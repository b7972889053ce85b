// diddy-trace: the robot's run as CSV, one line per message, for plots and tests.
//
//   diddy-trace [--duration SECONDS] [--output FILE]     (Ctrl-C ends it)
//
// Columns: channel,utime,x,y,bearing_deg,velocity,movement_state,has_destination
//   DIDDY_PHYSICAL_STATE: the pathfinder's estimate and decision
//   DIDDY_GROUND_TRUTH:   the simulator's true pose (movement_state and has_destination empty)
//   DIDDY_ENGINE_POWER:   x = left, y = right power (the other columns empty)
// Numbers are printed with 17 significant digits, so equal runs give equal files.

#include "bus.hpp"
#include "termination_signals.hpp"

#include <diddy/channels.hpp>
#include <diddy/engine_power_t.hpp>
#include <diddy/ground_truth_t.hpp>
#include <diddy/physical_state_t.hpp>

#include <CLI/CLI.hpp>

#include <csignal>
#include <cstdio>
#include <iostream>
#include <mutex>

using namespace diddy;

int main(int argc, char** argv) {
    CLI::App app{"diddy-trace: prints the robot's estimate, true pose and engine power as CSV"};
    double duration_s = 0.0;
    std::string output_path, lcm_url;
    app.add_option("--duration", duration_s, "seconds to record (default: until SIGINT or SIGTERM)");
    app.add_option("--output", output_path, "write to FILE instead of standard output");
    app.add_option("--lcm-url", lcm_url, "LCM URL (default: $LCM_DEFAULT_URL, else LCM's default)");
    CLI11_PARSE(app, argc, argv);

    FILE* out = stdout;
    if (!output_path.empty() && (out = std::fopen(output_path.c_str(), "w")) == nullptr) {
        std::cerr << "diddy-trace: cannot write " << output_path << "\n";
        return 1;
    }
    const sigset_t signals = host::block_termination_signals();

    std::unique_ptr<host::Bus> bus;
    try {
        bus = std::make_unique<host::Bus>(lcm_url);
    } catch (const host::BusError& error) {
        std::cerr << "diddy-trace: " << error.what() << "\n";
        return 1;
    }
    std::mutex output;
    std::fprintf(out, "channel,utime,x,y,bearing_deg,velocity,movement_state,has_destination\n");
    bus->subscribe(channel::physical_state, [&](const std::string&, const void* data, std::size_t size) {
        physical_state_t state{};
        if (state.decode(data, 0, static_cast<int>(size)) < 0) return;
        std::lock_guard lock(output);
        std::fprintf(out, "%s,%lld,%.17g,%.17g,%.17g,%.17g,%d,%d\n", channel::physical_state,
                     static_cast<long long>(state.utime), state.x, state.y, state.bearing_deg, state.velocity,
                     state.movement_state, state.has_destination ? 1 : 0);
    });
    bus->subscribe(channel::ground_truth, [&](const std::string&, const void* data, std::size_t size) {
        ground_truth_t truth{};
        if (truth.decode(data, 0, static_cast<int>(size)) < 0) return;
        std::lock_guard lock(output);
        std::fprintf(out, "%s,%lld,%.17g,%.17g,%.17g,%.17g,,\n", channel::ground_truth,
                     static_cast<long long>(truth.utime), truth.x, truth.y, truth.bearing_deg, truth.velocity);
    });
    bus->subscribe(channel::engine_power, [&](const std::string&, const void* data, std::size_t size) {
        engine_power_t power{};
        if (power.decode(data, 0, static_cast<int>(size)) < 0) return;
        std::lock_guard lock(output);
        std::fprintf(out, "%s,%lld,%d,%d,,,,\n", channel::engine_power, static_cast<long long>(power.utime),
                     power.left, power.right);
    });
    bus->start();

    if (duration_s > 0) {
        timespec timeout{static_cast<time_t>(duration_s), static_cast<long>((duration_s - static_cast<time_t>(duration_s)) * 1e9)};
        sigtimedwait(&signals, nullptr, &timeout);
    } else {
        host::wait_for_termination(signals);
    }
    bus->stop();
    std::fflush(out);
    if (out != stdout) std::fclose(out);
    return 0;
}
