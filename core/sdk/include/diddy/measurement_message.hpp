#pragma once
// A sensor's measurement as DIDDY_MEASUREMENT carries it: utime of the raw sample, the sensor's
// name, its number within the sensor's session, and the loads by description
// (diddy/load_names.hpp). SensorComponent publishes these; the benchmark's in-process loop
// (bench/limit) hands them to the pathfinder without the bus.

#include <diddy/measurement_t.hpp>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace diddy {

inline measurement_t measurement_message(int64_t utime, const std::string& sensor, int64_t seq, int64_t session,
                                         bool sim_time, const std::vector<std::pair<const char*, double>>& values) {
    measurement_t measurement{};
    measurement.utime = utime;
    measurement.sensor = sensor;
    measurement.seq = seq;
    measurement.session = session;
    measurement.sim_time = sim_time;
    for (const auto& [description, value] : values) {
        dataload_t load;
        load.description = description;
        load.value = value;
        measurement.loads.push_back(load);
    }
    measurement.n_loads = static_cast<int32_t>(measurement.loads.size());
    return measurement;
}

}  // namespace diddy
