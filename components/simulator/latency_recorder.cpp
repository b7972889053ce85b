#include "latency_recorder.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

namespace diddy::simulator {

void LatencyRecorder::sample_published(int64_t utime, SteadyTime at) {
    pending_.insert_or_assign(utime, at);
    if (pending_.size() > max_pending) {
        pending_.erase(pending_.begin());
    }
}

void LatencyRecorder::power_arrived(int64_t utime, SteadyTime at) {
    const auto published = pending_.find(utime);
    if (published == pending_.end()) {
        return;
    }
    latencies_us_.push_back(std::chrono::duration_cast<std::chrono::microseconds>(at - published->second).count());
    pending_.erase(published);
}

LatencySummary LatencyRecorder::summary() const {
    LatencySummary summary;
    summary.count = latencies_us_.size();
    if (latencies_us_.empty()) {
        return summary;
    }
    std::vector<int64_t> sorted = latencies_us_;
    std::sort(sorted.begin(), sorted.end());
    const auto rank = [&](double percent) {
        const auto index = static_cast<std::size_t>(std::ceil(percent / 100.0 * static_cast<double>(sorted.size())));
        return sorted[std::clamp<std::size_t>(index, 1, sorted.size()) - 1];
    };
    summary.p50_us = rank(50.0);
    summary.p99_us = rank(99.0);
    summary.max_us = sorted.back();
    return summary;
}

std::string latency_report_json(const LatencySummary& latency, uint64_t lockstep_timeouts, uint64_t clamped_powers) {
    const nlohmann::json report = {
        {"count", latency.count},
        {"p50_us", latency.p50_us},
        {"p99_us", latency.p99_us},
        {"max_us", latency.max_us},
        {"lockstep_timeouts", lockstep_timeouts},
        {"clamped_powers", clamped_powers},
    };
    return report.dump(2) + "\n";
}

}  // namespace diddy::simulator
