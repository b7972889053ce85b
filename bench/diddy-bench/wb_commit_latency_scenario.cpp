#include "wb_commit_latency_scenario.hpp"

#include "bench_message.hpp"
#include "bus.hpp"
#include "percentile.hpp"
#include "whiteboard_bench.hpp"

#include <diddy/channels.hpp>
#include <diddy/db_commit_t.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>
#include <string>
#include <thread>
#include <utility>

namespace diddy::bench {

namespace {

struct Announced {
    int64_t last_id;
    int64_t arrived_us;
};

CommitLatency measure_rate(const BenchPaths& paths, const BenchOptions& options, const std::string& url, double rate) {
    const Workspace workspace(paths, "wb_commit_latency/" + std::to_string(static_cast<int64_t>(rate)) + "hz");
    const auto database = workspace.file("whiteboard.db");
    DbwriterProcess writer(paths, database, url, workspace.file("dbwriter.log"));

    CommitLatency result;
    result.rate_hz = rate;
    std::mutex mutex;
    std::vector<Announced> announced;
    {
        runtime::Bus bus(url);
        bus.subscribe(diddy::channel::db_commit, [&](const std::string&, const void* data, std::size_t size) {
            const int64_t now = monotonic_microseconds();
            diddy::db_commit_t commit{};
            if (commit.decode(data, 0, static_cast<int>(size)) < 0) return;
            std::lock_guard lock(mutex);
            announced.push_back({commit.last_measurement_id, now});
        });
        bus.start();
        std::this_thread::sleep_for(std::chrono::milliseconds(200));

        // Paced as raw_lcm_hop is: keep the phase, skip ticks after a stall.
        const int64_t total = static_cast<int64_t>(std::llround(rate * options.wb_commit_seconds));
        const auto period = std::chrono::microseconds(static_cast<int64_t>(1e6 / rate));
        auto next = std::chrono::steady_clock::now() + period;
        std::string buffer;
        for (int64_t seq = 0; seq < total; ++seq) {
            std::this_thread::sleep_until(next);
            const auto now = std::chrono::steady_clock::now();
            next += period;
            if (next < now) next = now + period;
            const diddy::measurement_t message = make_whiteboard_measurement(seq);
            buffer.resize(static_cast<std::size_t>(message.getEncodedSize()));
            message.encode(buffer.data(), 0, static_cast<int>(buffer.size()));
            if (bus.publish(diddy::channel::measurement, buffer.data(), buffer.size()) == 0) ++result.published;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(500));  // the last commits in flight
        bus.stop();
    }
    result.writer = writer.stop();

    std::sort(announced.begin(), announced.end(),
              [](const Announced& a, const Announced& b) { return a.last_id < b.last_id; });
    result.commits = static_cast<int64_t>(announced.size());
    std::vector<double> latencies;
    const auto rows = stored_rows(database);
    result.stored = static_cast<int64_t>(rows.size());
    for (const StoredRow& row : rows) {
        const auto covering = std::lower_bound(announced.begin(), announced.end(), row.id,
                                               [](const Announced& a, int64_t id) { return a.last_id < id; });
        if (covering == announced.end()) {
            ++result.uncovered;
            continue;
        }
        if (row.seq >= kCommitWarmup) latencies.push_back(static_cast<double>(covering->arrived_us - row.utime));
    }
    result.measured = static_cast<int64_t>(latencies.size());
    result.p50_us = percentile(latencies, 50);
    result.p99_us = percentile(latencies, 99);
    result.max_us = percentile(latencies, 100);
    return result;
}

}  // namespace

std::vector<CommitLatency> measure_commit_latency(const BenchPaths& paths, const BenchOptions& options, int port) {
    const std::string url = lcm_url_for_port(port);
    std::vector<CommitLatency> results;
    for (const double rate : options.wb_commit_rates) {
        results.push_back(measure_rate(paths, options, url, rate));
    }
    return results;
}

}  // namespace diddy::bench
