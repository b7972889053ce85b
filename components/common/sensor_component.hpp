#pragma once
// What every sensor component shares: it numbers the measurements of its sensor (+1 each,
// so gaps reveal loss downstream), hands that count across a reload so the numbering never
// restarts, and counts and logs the readings it rejects without flooding the log.

#include <diddy/channels.hpp>
#include <diddy/component.hpp>
#include <diddy/measurement_t.hpp>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace diddy::components {

class SensorComponent : public diddy::Component {
public:
    // The sensor's name in its measurements: config `sensor`, else the instance name.
    explicit SensorComponent(diddy::Context& context)
        : Component(context), sensor_(config().get<std::string>("sensor", context.name())) {}

    std::optional<std::string> save_state() override { return std::to_string(last_seq_); }
    diddy::Result restore_state(const std::string& saved) override {
        last_seq_ = std::stoll(saved);
        return diddy::Result::success();
    }

protected:
    // Publishes the next measurement on DIDDY_MEASUREMENT, stamped with the raw sample's utime.
    void publish_measurement(int64_t utime, const std::vector<std::pair<const char*, double>>& values) {
        diddy::measurement_t measurement;
        measurement.utime = utime;
        measurement.sensor = sensor_;
        measurement.seq = ++last_seq_;
        for (const auto& [description, value] : values) {
            diddy::dataload_t load;
            load.description = description;
            load.value = value;
            measurement.loads.push_back(load);
        }
        measurement.n_loads = static_cast<int32_t>(measurement.loads.size());
        context().publish(diddy::channel::measurement, measurement);
    }

    // Counts a reading that cannot become a measurement; logs the first and every 1000th.
    void reject(const std::string& why) {
        if (++rejected_ == 1 || rejected_ % 1000 == 0) {
            log().warn("rejected a reading: {}; {} so far", why, rejected_);
        }
    }

private:
    const std::string sensor_;
    int64_t last_seq_ = 0;
    uint64_t rejected_ = 0;
};

}  // namespace diddy::components
