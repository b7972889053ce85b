#include "measurement.hpp"

#include "text.hpp"

#include <array>
#include <cmath>
#include <string_view>

namespace diddy::pathfinder {

namespace {

constexpr std::array<std::string_view, 5> known_descriptions = {"bearing", "x", "y", "z", "breaking"};

bool known(const std::string& description) {
    for (std::string_view name : known_descriptions) {
        if (description == name) return true;
    }
    return false;
}

bool from_accelerometer(const std::string& description) { return description != "bearing"; }

MeasurementCheck rejected(std::string why) { return {std::nullopt, std::move(why)}; }

}  // namespace

MeasurementCheck check_measurement(const Reading& reading, const MeasurementLimits& limits) {
    if (reading.loads.empty()) {
        return rejected("no loads");
    }
    SensorSample sample;
    sample.utime = reading.utime;
    bool accelerometer = false;
    std::vector<std::string_view> seen;
    for (const Load& load : reading.loads) {
        if (!known(load.description)) {
            return rejected("unknown load description '" + load.description +
                            "' (expected bearing, x, y, z or breaking)");
        }
        for (std::string_view earlier : seen) {
            if (earlier == load.description) {
                return rejected("load '" + load.description + "' appears twice");
            }
        }
        seen.push_back(load.description);
        if (!std::isfinite(load.value)) {
            return rejected("load '" + load.description + "' is not finite (" + number_text(load.value) + ")");
        }
        accelerometer = accelerometer || from_accelerometer(load.description);
        if (load.description == "bearing") {
            sample.bearing_deg = load.value;
        } else if (load.description == "x") {
            if (std::abs(load.value) > limits.max_acceleration_mps2) {
                return rejected("load 'x' = " + number_text(load.value) + " m/s^2 is beyond +-" +
                                number_text(limits.max_acceleration_mps2) + " (max_acceleration_mps2)");
            }
            sample.acceleration_x_mps2 = load.value;
        }
    }
    if (accelerometer && !sample.acceleration_x_mps2) {
        return rejected("accelerometer measurement without an 'x' load");
    }
    return {sample, {}};
}

}  // namespace diddy::pathfinder
