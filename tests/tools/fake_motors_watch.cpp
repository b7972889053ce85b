// fake-motors-watch: for the deadman's end-to-end test and benchmark. Waits until the fake
// world's board drives its motors (DIDDY_FAKE_MOTORS), then kills a process (kill -9 PID) and
// reports how long after the kill the board's motors were both off:
//
//   fake-motors-watch --kill PID [--within-ms 2000]
//   motors off 262.4 ms after kill -9 of 4711 (deadman or failsafe)
//
// Exit 0 when they went off within --within-ms, 1 when not, 2 on a usage or bus error.

#include <diddy/channels.hpp>
#include <diddy/fake_motors_t.hpp>

#include "bus.hpp"
#include "wall_clock.hpp"

#include <CLI/CLI.hpp>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <thread>

int main(int argc, char** argv) {
    CLI::App app{"kill a process once the fake board's motors run; report when they stop"};
    int pid = 0;
    double within_ms = 2000.0;
    app.add_option("--kill", pid, "the process to kill -9 once the motors run")->required()->check(CLI::PositiveNumber);
    app.add_option("--within-ms", within_ms, "how long the motors may take to stop");
    CLI11_PARSE(app, argc, argv);

    std::atomic<bool> running{false};
    std::atomic<int64_t> off_at{0};
    std::atomic<int64_t> killed_at{0};
    try {
        diddy::runtime::Bus bus("");
        bus.subscribe<diddy::fake_motors_t>(diddy::channel::fake_motors, [&](const diddy::fake_motors_t& motors) {
            const bool on = motors.motor1 != 0.0 || motors.motor2 != 0.0;
            if (on && killed_at == 0) running = true;
            if (!on && killed_at != 0 && off_at == 0) off_at = diddy::runtime::wall_utime();
        });
        bus.start();
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
        while (!running && std::chrono::steady_clock::now() < deadline) {
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
        if (!running) {
            std::fprintf(stderr, "fake-motors-watch: the fake board's motors never ran within 30 s\n");
            return 1;
        }
        killed_at = diddy::runtime::wall_utime();
        if (::kill(pid, SIGKILL) != 0) {
            std::perror("fake-motors-watch: kill");
            return 2;
        }
        const auto stop_by = std::chrono::steady_clock::now() + std::chrono::milliseconds(static_cast<int>(within_ms) + 500);
        while (off_at == 0 && std::chrono::steady_clock::now() < stop_by) {
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
    } catch (const diddy::runtime::BusError& error) {
        std::fprintf(stderr, "fake-motors-watch: %s\n", error.what());
        return 2;
    }
    if (off_at == 0) {
        std::printf("motors still on %.0f ms after kill -9 of %d\n", within_ms + 500, pid);
        return 1;
    }
    const double elapsed_ms = static_cast<double>(off_at - killed_at) / 1000.0;
    std::printf("motors off %.1f ms after kill -9 of %d\n", elapsed_ms, pid);
    return elapsed_ms <= within_ms ? 0 : 1;
}
