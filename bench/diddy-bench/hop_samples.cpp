#include "hop_samples.hpp"

#include "bench_setup.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

namespace diddy::bench {

HopSummary summarize(const std::vector<HopMeasurement>& rounds, int64_t warmup) {
    HopSummary summary;
    std::vector<double> latencies;
    for (const auto& round : rounds) {
        summary.sent += round.sent;
        std::vector<bool> seen(static_cast<std::size_t>(std::max<int64_t>(round.sent, 0)), false);
        for (const auto& sample : round.received) {
            if (sample.seq < 0 || sample.seq >= round.sent || seen[static_cast<std::size_t>(sample.seq)]) {
                continue;  // not from this round, or a duplicate
            }
            seen[static_cast<std::size_t>(sample.seq)] = true;
            ++summary.received;
            if (sample.seq >= warmup) {
                latencies.push_back(static_cast<double>(sample.latency_us));
            }
        }
    }
    summary.lost = summary.sent - summary.received;
    summary.measured = static_cast<int64_t>(latencies.size());
    summary.p50_us = percentile(latencies, 50);
    summary.p99_us = percentile(latencies, 99);
    summary.max_us = latencies.empty() ? 0 : *std::max_element(latencies.begin(), latencies.end());
    return summary;
}

int64_t read_sent_count(const std::filesystem::path& file) {
    std::ifstream in(file);
    std::string word;
    int64_t sent = -1;
    if (!(in >> word >> sent) || word != "sent" || sent < 0) {
        throw BenchError(file.string() + " does not read \"sent N\"; the sender did not finish");
    }
    return sent;
}

std::vector<HopSample> read_receiver_samples(const std::filesystem::path& file) {
    std::ifstream in(file);
    if (!in) {
        throw BenchError("no receiver report at " + file.string() + "; see the host log beside it");
    }
    std::vector<HopSample> samples;
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream fields(line);
        HopSample sample{};
        if (fields >> sample.seq >> sample.sent_us >> sample.latency_us) {
            samples.push_back(sample);
        }
    }
    return samples;
}

}  // namespace diddy::bench
