#include "measurement.hpp"

#include "text.hpp"

#include <diddy/load_names.hpp>

#include <array>
#include <cmath>
#include <string_view>

namespace diddy::pathfinder {

namespace {

constexpr std::array<std::string_view, 5> known_descriptions = {load::bearing, load::x, load::y, load::z,
                                                                 load::breaking};

bool known(const std::string& description) {
    for (std::string_view name : known_descriptions) {
        if (description == name) return true;
    }
    return false;
}

bool from_accelerometer(const std::string& description) { return description != load::bearing; }

MeasurementCheck rejected(std::string why) { return {std::nullopt, std::move(why)}; }

}  // namespace

MeasurementCheck check_measurement(const Reading& reading, const MeasurementLimits& limits) {
    if (reading.loads.empty()) {
        return rejected("no loads");
    }
    Sample sample;
    sample.utime = reading.utime;
    bool accelerometer = false;
    std::vector<std::string_view> seen;
    for (const Load& entry : reading.loads) {
        if (!known(entry.description)) {
            return rejected("unknown load description '" + entry.description +
                            "' (expected bearing, x, y, z or breaking)");
        }
        for (std::string_view earlier : seen) {
            if (earlier == entry.description) {
                return rejected("load '" + entry.description + "' appears twice");
            }
        }
        seen.push_back(entry.description);
        if (!std::isfinite(entry.value)) {
            return rejected("load '" + entry.description + "' is not finite (" + number_text(entry.value) + ")");
        }
        accelerometer = accelerometer || from_accelerometer(entry.description);
        if (entry.description == load::bearing) {
            sample.bearing_deg = entry.value;
        } else if (entry.description == load::x) {
            if (std::abs(entry.value) > limits.max_acceleration_mps2) {
                return rejected("load 'x' = " + number_text(entry.value) + " m/s^2 is beyond +-" +
                                number_text(limits.max_acceleration_mps2) + " (max_acceleration_mps2)");
            }
            sample.acceleration_x_mps2 = entry.value;
        }
    }
    if (accelerometer && !sample.acceleration_x_mps2) {
        return rejected("accelerometer measurement without an 'x' load");
    }
    return {sample, {}};
}

}  // namespace diddy::pathfinder
