#pragma once
// One sensor measurement as the pathfinder receives it, from the bus (measurement_t) or from
// the whiteboard (whiteboard::StoredMeasurement): both have the same fields, so one template
// turns either into a Reading without the pathfinder's logic knowing LCM.

#include <cstdint>
#include <string>
#include <vector>

namespace diddy::pathfinder {

struct Load {
    std::string description;
    double value = 0.0;
};

struct Reading {
    int64_t utime = 0;
    std::string sensor;
    int64_t seq = 0;
    std::vector<Load> loads;
};

// Anything with utime, sensor, seq and loads that have description and value.
template <class Measurement>
Reading reading_of(const Measurement& measurement) {
    Reading reading;
    reading.utime = measurement.utime;
    reading.sensor = measurement.sensor;
    reading.seq = measurement.seq;
    reading.loads.reserve(measurement.loads.size());
    for (const auto& load : measurement.loads) {
        reading.loads.push_back({load.description, load.value});
    }
    return reading;
}

}  // namespace diddy::pathfinder
