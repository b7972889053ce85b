#include "reload_scenario.hpp"

#include "host_control.hpp"
#include "host_process.hpp"

#include "bench_message.hpp"

#include <chrono>
#include <regex>
#include <thread>

namespace diddy::bench {

double reported_reload_ms(const std::string& reply_message) {
    // The host prints the figure with 3 significant digits: "in 4.2 ms", or "in 1.23e+03 ms".
    static const std::regex figure(R"( in ([0-9.]+(e[+-]?[0-9]+)?) ms)");
    std::smatch match;
    return std::regex_search(reply_message, match, figure) ? std::stod(match[1].str()) : -1.0;
}

HopMeasurement witness_during_reloads(const ReloadMeasurement& measurement, bool during) {
    HopMeasurement part;
    part.sent = measurement.witness.sent;
    for (const auto& sample : measurement.witness.received) {
        const bool in_window =
            sample.sent_us >= measurement.reloads_began_us && sample.sent_us <= measurement.reloads_ended_us;
        if (in_window == during) part.received.push_back(sample);
    }
    return part;
}

ReloadMeasurement measure_reloads(const BenchPaths& paths, const BenchOptions& options, int port) {
    const Workspace workspace(paths, "reload");
    const std::string url = lcm_url_for_port(port);
    const auto config = workspace.write_config(toml::table{
        {"witness", toml::table{{"channel", "BENCH_RELOAD"}, {"output", workspace.file("witness.txt").string()}}},
        {"reloaded", toml::table{{"channel", "BENCH_RELOAD"}}},
        {"sender", toml::table{{"channel", "BENCH_RELOAD"},
                               {"rate_hz", options.rate_hz},
                               {"output", workspace.file("sender.txt").string()}}},
    });
    const std::string receiver = paths.bench_component("bench_receiver").string();
    HostProcess host(HostLaunch{paths.diddy_host(), "bench_reload", url, config,
                                {"witness=" + receiver, "reloaded=" + receiver}, workspace.file("bench_reload.log")});

    ReloadMeasurement measurement;
    HostControl control(url);
    control.wait_until_active(host.name(), {"witness", "reloaded"});
    control.request(host.name(), "install", "sender", paths.bench_component("bench_sender").string());
    std::this_thread::sleep_for(std::chrono::milliseconds(500));  // traffic flowing before the first reload

    measurement.reloads_began_us = monotonic_microseconds();
    for (int reload = 0; reload < options.reloads; ++reload) {
        const auto sent = std::chrono::steady_clock::now();
        const auto reply = control.request(host.name(), "reload", "reloaded");
        const auto answered = std::chrono::steady_clock::now();
        measurement.round_trip_ms.push_back(std::chrono::duration<double, std::milli>(answered - sent).count());
        measurement.host_ms.push_back(reported_reload_ms(reply.message));
        if (reply.message.find("old library unmapped") == std::string::npos) {
            ++measurement.not_unmapped;
        }
        std::this_thread::sleep_for(options.pause_between_reloads);
    }
    measurement.reloads_ended_us = monotonic_microseconds();

    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    control.request(host.name(), "stop", "sender");  // its on_stop writes how many it sent
    std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the last ones in flight
    host.terminate();  // the witness writes its samples in on_stop

    measurement.witness.sent = read_sent_count(workspace.file("sender.txt"));
    measurement.witness.received = read_receiver_samples(workspace.file("witness.txt"));
    return measurement;
}

}  // namespace diddy::bench
