#include "wb_ingest_lcm_scenario.hpp"

#include "bus.hpp"
#include "process_usage.hpp"
#include "whiteboard_bench.hpp"

#include <diddy/channels.hpp>

#include <chrono>
#include <cmath>
#include <string>
#include <thread>

namespace diddy::bench {

namespace {

using Clock = std::chrono::steady_clock;

LcmIngestStep measure_step(const BenchPaths& paths, const BenchOptions& options, const std::string& url, double rate) {
    const Workspace workspace(paths, "wb_ingest_lcm/" + std::to_string(static_cast<int64_t>(rate)) + "hz");
    const auto database = workspace.file("whiteboard.db");
    DbwriterProcess writer(paths, database, url, workspace.file("dbwriter.log"));
    runtime::Bus bus(url);  // publishes only: never subscribed, never in the group

    LcmIngestStep step;
    step.rate_hz = rate;
    const int64_t total = static_cast<int64_t>(std::llround(rate * options.wb_step_seconds));
    const UdpCounters udp_before = udp_counters();
    const CpuTime cpu_before = cpu_time(writer.pid());
    std::string buffer;
    const auto began = Clock::now();
    for (int64_t seq = 0; seq < total;) {
        const double elapsed = std::chrono::duration<double>(Clock::now() - began).count();
        const int64_t due = std::min<int64_t>(total, static_cast<int64_t>(elapsed * rate) + 1);
        for (; seq < due; ++seq) {
            const diddy::measurement_t message = make_whiteboard_measurement(seq);
            buffer.resize(static_cast<std::size_t>(message.getEncodedSize()));
            message.encode(buffer.data(), 0, static_cast<int>(buffer.size()));
            if (bus.publish(diddy::channel::measurement, buffer.data(), buffer.size()) == 0) {
                ++step.published;
            } else {
                ++step.publish_failures;
            }
        }
        if (seq < total) std::this_thread::sleep_for(std::chrono::microseconds(100));
    }
    const auto published_at = Clock::now();
    step.publish_seconds = std::chrono::duration<double>(published_at - began).count();
    step.backlog_at_end = total - newest_measurement_id(database);

    // Drained when every one is in, or the rows have not grown for a second.
    int64_t rows = newest_measurement_id(database);
    auto last_growth = published_at;
    while (rows < total && Clock::now() - last_growth < std::chrono::seconds(1)) {
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
        const int64_t now_rows = newest_measurement_id(database);
        if (now_rows != rows) last_growth = Clock::now();
        rows = now_rows;
    }
    const auto drained_at = rows >= total ? Clock::now() : last_growth;
    step.drain_seconds = std::chrono::duration<double>(drained_at - published_at).count();
    const CpuTime cpu_after = cpu_time(writer.pid());
    step.writer_cpu_percent = 100.0 * (cpu_after.clock_seconds - cpu_before.clock_seconds) /
                              std::chrono::duration<double>(Clock::now() - began).count();
    step.kernel_drops = udp_counters().receive_buffer_errors - udp_before.receive_buffer_errors;
    step.writer = writer.stop();
    step.stored = distinct_seqs(database);
    return step;
}

}  // namespace

std::vector<LcmIngestStep> measure_lcm_ingest(const BenchPaths& paths, const BenchOptions& options, int port) {
    const std::string url = lcm_url_for_port(port);
    std::vector<LcmIngestStep> steps;
    for (const double rate : options.wb_rates) {
        steps.push_back(measure_step(paths, options, url, rate));
    }
    return steps;
}

}  // namespace diddy::bench
