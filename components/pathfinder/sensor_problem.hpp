#pragma once
// What the pathfinder's status says while it holds the robot stopped for silent sensors:
// which input is missing and from which sensor, and, when all are silent, what is actually
// missing: the sensors, or (in whiteboard mode) diddy-dbwriter.

#include "sensor_watch.hpp"
#include "writer_watch.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace diddy::pathfinder {

// What the component knows of where measurements come from.
struct SourceFacts {
    bool whiteboard = false;                        // else DIDDY_MEASUREMENT, directly
    std::string database;                           // the whiteboard, in whiteboard mode
    WriterFacts writer;                             // its diddy-dbwriter, in whiteboard mode
};

// e.g. "no bearing from 'magnetometer' for 612 ms (stale_after_ms = 500): robot stopped; the
// acceleration still comes from 'accelerometer'". Empty when nothing is silent.
std::string silence_problem(const std::vector<Silence>& silent, int64_t stale_after_us, const SourceFacts& source);
// The same problem without its lengths: what stays the same while the silence only grows
// (ProblemReport refreshes the length now and then, not at every message).
std::string silence_identity(std::vector<Silence> silent, int64_t stale_after_us, SourceFacts source);

}  // namespace diddy::pathfinder
