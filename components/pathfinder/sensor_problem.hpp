#pragma once
// What the pathfinder's status says while it holds the robot stopped for silent sensors:
// which input is missing and from which sensor, and, when all are silent, what is actually
// missing: the sensors, or (in whiteboard mode) diddy-dbwriter.

#include "sensor_watch.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace diddy::pathfinder {

// What the component knows of where measurements come from.
struct SourceFacts {
    bool whiteboard = false;                        // else DIDDY_MEASUREMENT, directly
    std::string database;                           // the whiteboard, in whiteboard mode
    std::optional<int64_t> since_writer_status_us;  // wall clock since its diddy-dbwriter's last status
};

// e.g. "no bearing from 'magnetometer' for 612 ms (stale_after_ms = 500): robot stopped; the
// acceleration still comes from 'accelerometer'". Empty when nothing is silent.
std::string silence_problem(const std::vector<Silence>& silent, int64_t stale_after_us, const SourceFacts& source);

}  // namespace diddy::pathfinder
