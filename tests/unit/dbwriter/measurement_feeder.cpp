// measurement-feeder: publishes measurement_t on DIDDY_MEASUREMENT for the dbwriter's tests.
//
//   measurement-feeder --count N [--rate HZ] [--sensor NAME] [--first-seq S] [--skip SEQ...]
//                      [--malformed M]
//
// Seqs first-seq .. first-seq+N-1, minus the skipped ones (a gap the writer must count),
// each with two loads ("x" = seq, "y" = -seq). --malformed publishes M undecodable packets
// first. Prints one line at the end: "published P (seq A..B, skipped K)".

#include "bus.hpp"

#include <diddy/channels.hpp>
#include <diddy/measurement_t.hpp>

#include <CLI/CLI.hpp>

#include <chrono>
#include <iostream>
#include <set>
#include <thread>

using namespace diddy;

int main(int argc, char** argv) {
    CLI::App app{"measurement-feeder: publishes numbered measurement_t for the dbwriter's tests"};
    int64_t count = 100, first_seq = 1;
    double rate_hz = 1000;
    int malformed = 0;
    std::string sensor = "feeder", lcm_url;
    std::vector<int64_t> skip;
    app.add_option("--count", count, "measurements (seqs) to number")->capture_default_str();
    app.add_option("--rate", rate_hz, "per second; 0 = as fast as possible")->capture_default_str();
    app.add_option("--sensor", sensor, "the sensor's name")->capture_default_str();
    app.add_option("--first-seq", first_seq, "the first seq")->capture_default_str();
    app.add_option("--skip", skip, "seqs not to publish");
    app.add_option("--malformed", malformed, "undecodable packets to publish first");
    app.add_option("--lcm-url", lcm_url, "LCM URL (default: $LCM_DEFAULT_URL)");
    CLI11_PARSE(app, argc, argv);

    std::unique_ptr<runtime::Bus> bus;
    try {
        bus = std::make_unique<runtime::Bus>(lcm_url);
    } catch (const runtime::BusError& error) {
        std::cerr << "measurement-feeder: " << error.what() << "\n";
        return 1;
    }
    const std::string garbage = "not a measurement_t";
    for (int i = 0; i < malformed; ++i) bus->publish(channel::measurement, garbage.data(), garbage.size());

    const std::set<int64_t> skipped(skip.begin(), skip.end());
    const auto start = std::chrono::steady_clock::now();
    int64_t published = 0;
    for (int64_t i = 0; i < count; ++i) {
        const int64_t seq = first_seq + i;
        if (rate_hz > 0) {
            std::this_thread::sleep_until(start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                      std::chrono::duration<double>(static_cast<double>(i) / rate_hz)));
        }
        if (skipped.count(seq)) continue;
        measurement_t measurement{};
        measurement.utime = std::chrono::duration_cast<std::chrono::microseconds>(
                                std::chrono::system_clock::now().time_since_epoch())
                                .count();
        measurement.sensor = sensor;
        measurement.seq = seq;
        measurement.loads = {{"x", static_cast<double>(seq)}, {"y", -static_cast<double>(seq)}};
        measurement.n_loads = static_cast<int32_t>(measurement.loads.size());
        if (bus->publish(channel::measurement, measurement) == 0) ++published;
    }
    std::cout << "published " << published << " (seq " << first_seq << ".." << first_seq + count - 1 << ", skipped "
              << skipped.size() << ")" << std::endl;
    return 0;
}
