#pragma once
// The last minute of the robot, ten samples a second: what a page just opened draws its
// trails and plots from (the event stream then brings each new sample).

#include <cstddef>
#include <deque>
#include <optional>

namespace diddy::panel {

struct Sample {
    long long t_ms = 0;                    // wall clock
    double x = 0.0, y = 0.0;               // the estimate
    std::optional<double> truth_x, truth_y;
    double velocity = 0.0;
    std::optional<double> bearing_error_deg;  // to the destination, minus the robot's bearing
    std::optional<double> distance_m;         // to the destination
};

class SampleHistory {
public:
    static constexpr long long kPeriodMs = 100;
    static constexpr std::size_t kCapacity = 600;  // 60 s

    void add(const Sample& sample);
    const std::deque<Sample>& samples() const { return samples_; }
    const Sample* newest() const { return samples_.empty() ? nullptr : &samples_.back(); }

private:
    std::deque<Sample> samples_;
};

}  // namespace diddy::panel
