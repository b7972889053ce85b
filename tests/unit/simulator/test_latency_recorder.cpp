#include "latency_recorder.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <chrono>

using namespace diddy::simulator;
using namespace std::chrono_literals;

TEST_CASE("latency percentiles are nearest-rank over the answered samples") {
    LatencyRecorder recorder;
    const std::chrono::steady_clock::time_point start{};
    for (int i = 1; i <= 100; ++i) {
        recorder.sample_published(i, start);
    }
    for (int i = 100; i >= 1; --i) {  // answers in any order
        recorder.power_arrived(i, start + std::chrono::microseconds(i));
    }
    const LatencySummary summary = recorder.summary();
    CHECK(summary.count == 100);
    CHECK(summary.p50_us == 50);
    CHECK(summary.p99_us == 99);
    CHECK(summary.max_us == 100);
}

TEST_CASE("only the first power with a sample's utime counts and unknown utimes are ignored") {
    LatencyRecorder recorder;
    const std::chrono::steady_clock::time_point start{};
    recorder.sample_published(10, start);
    recorder.power_arrived(10, start + 3ms);
    recorder.power_arrived(10, start + 9ms);
    recorder.power_arrived(11, start + 1ms);
    const LatencySummary summary = recorder.summary();
    CHECK(summary.count == 1);
    CHECK(summary.max_us == 3000);
    CHECK(LatencyRecorder().summary().count == 0);
}

TEST_CASE("the latency report holds every field the brief names") {
    const auto report = nlohmann::json::parse(latency_report_json({3, 1200, 4800, 5100}, 2, 7));
    CHECK(report.at("count") == 3);
    CHECK(report.at("p50_us") == 1200);
    CHECK(report.at("p99_us") == 4800);
    CHECK(report.at("max_us") == 5100);
    CHECK(report.at("lockstep_timeouts") == 2);
    CHECK(report.at("clamped_powers") == 7);
}
