#pragma once
// Small lane drawings the tests build graphs from, and a lanes file written to a temporary folder.

#include "lane_graph.hpp"

#include <filesystem>
#include <string>

namespace diddy::traffic::testing {

// A ring of four lanes round a 2 m square, anticlockwise from (1, 1): one-way, every node a stop
// but the corners (which are not forks, so they are stops too).
LaneDrawing square_ring();

// Writes text to a fresh file NAME in a temporary folder and returns its path.
std::filesystem::path write_file(const std::string& name, const std::string& text);

}  // namespace diddy::traffic::testing
