#pragma once
// What every sensor component does with its output: number the measurements of one sensor
// (+1 each, so gaps reveal loss downstream) and build measurement_t from named values.
// The count is part of the state a sensor hands across a reload, so numbering never restarts.

#include <diddy/measurement_t.hpp>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace diddy::components {

class MeasurementSequence {
public:
    explicit MeasurementSequence(std::string sensor) : sensor_(std::move(sensor)) {}

    diddy::measurement_t next(int64_t utime, const std::vector<std::pair<const char*, double>>& values) {
        diddy::measurement_t measurement;
        measurement.utime = utime;  // causal: the raw sample's time
        measurement.sensor = sensor_;
        measurement.seq = ++last_seq_;
        for (const auto& [description, value] : values) {
            diddy::dataload_t load;
            load.description = description;
            load.value = value;
            measurement.loads.push_back(load);
        }
        measurement.n_loads = static_cast<int32_t>(measurement.loads.size());
        return measurement;
    }

    int64_t last_seq() const { return last_seq_; }
    void resume_after(int64_t seq) { last_seq_ = seq; }

private:
    std::string sensor_;
    int64_t last_seq_ = 0;
};

}  // namespace diddy::components
