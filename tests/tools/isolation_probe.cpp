// isolation-probe: the bus side of the isolation tests (tests/components/crash_component.cpp,
// sequence_counter.cpp, echo_component.cpp), for the end-to-end tests and the benchmark.
//   isolation-probe crash WAY         asks the crasher to crash that way (1 segfault ... 6 throw)
//   isolation-probe counted           the sequence counter's next report: "heard N missed M"
//                                     (--channel: its report_channel)
//   isolation-probe alive             the crasher's next tick: "heard N pid P"
//   isolation-probe pings N           N pings to the echo component, 20 ms apart; prints each
//                                     pong as "utime left right", in the order they came

#include "bus.hpp"

#include <diddy/command_t.hpp>
#include <diddy/engine_power_t.hpp>

#include <CLI/CLI.hpp>

#include <chrono>
#include <condition_variable>
#include <iostream>
#include <mutex>
#include <thread>

using namespace std::chrono_literals;

namespace {

template <class Message>
int print_next(diddy::runtime::Bus& bus, const std::string& channel, double timeout_s,
               std::function<void(const Message&)> print) {
    std::mutex mutex;
    std::condition_variable heard;
    std::optional<Message> got;
    bus.subscribe<Message>(channel, [&](const Message& message) {
        std::lock_guard lock(mutex);
        if (!got) got = message;
        heard.notify_all();
    });
    bus.start();
    std::unique_lock lock(mutex);
    if (!heard.wait_for(lock, std::chrono::duration<double>(timeout_s), [&] { return got.has_value(); })) {
        std::cerr << "isolation-probe: nothing on " << channel << " within " << timeout_s << " s\n";
        return 1;
    }
    print(*got);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"isolation-probe: the bus side of the isolation tests"};
    app.require_subcommand(1);
    double timeout_s = 3.0;
    app.add_option("--timeout", timeout_s, "seconds to wait for an answer");
    int way = 0, pings = 0;
    auto* crash = app.add_subcommand("crash", "ask the crasher to crash");
    crash->add_option("way", way, "1 segfault, 2 abort, 3 hang, 4 escaped exception, 5 out of memory, 6 throw")
        ->required();
    auto* counted = app.add_subcommand("counted", "the sequence counter's next report");
    std::string counted_channel = "TEST_COUNTED";
    counted->add_option("--channel", counted_channel, "its report_channel");
    auto* alive = app.add_subcommand("alive", "the crasher's next tick");
    auto* ping = app.add_subcommand("pings", "ping the echo component");
    ping->add_option("count", pings, "how many")->required();
    CLI11_PARSE(app, argc, argv);

    diddy::runtime::Bus bus("");
    if (crash->parsed()) {
        diddy::command_t command{};
        command.x = way;
        return bus.publish("TEST_CRASH", command) == 0 ? 0 : 1;
    }
    if (counted->parsed()) {
        return print_next<diddy::command_t>(bus, counted_channel, timeout_s, [](const diddy::command_t& report) {
            std::cout << "heard " << static_cast<int64_t>(report.x) << " missed " << static_cast<int64_t>(report.y)
                      << "\n";
        });
    }
    if (alive->parsed()) {
        return print_next<diddy::engine_power_t>(bus, "TEST_CRASH_ALIVE", timeout_s,
                                                 [](const diddy::engine_power_t& tick) {
                                                     std::cout << "heard " << tick.utime << " pid " << tick.left << "\n";
                                                 });
    }
    std::mutex mutex;
    std::vector<diddy::engine_power_t> pongs;
    bus.subscribe<diddy::engine_power_t>("TEST_PONG", [&](const diddy::engine_power_t& pong) {
        std::lock_guard lock(mutex);
        pongs.push_back(pong);
    });
    bus.start();
    for (int i = 1; i <= pings; ++i) {
        diddy::command_t command{};
        command.utime = i;
        command.x = i;
        bus.publish("TEST_PING", command);
        std::this_thread::sleep_for(20ms);
    }
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (std::chrono::steady_clock::now() < deadline) {
        {
            std::lock_guard lock(mutex);
            if (static_cast<int>(pongs.size()) >= pings) break;
        }
        std::this_thread::sleep_for(10ms);
    }
    bus.stop();
    for (const auto& pong : pongs) std::cout << pong.utime << " " << pong.left << " " << pong.right << "\n";
    return static_cast<int>(pongs.size()) == pings ? 0 : 1;
}
