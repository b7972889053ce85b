#pragma once
// The obstacle benchmark's picture of a map (PNG, through libpng): the map's walls, the boxes
// the map lacks, every run's true route, its start and goal, and a red ring where the robot
// touched something. bench/README.md shows them. The fleet's picture (bench/fleet) draws each
// robot's route in a colour of its own.

#include "obstacles.hpp"     // diddy::map's
#include "occupancy_grid.hpp"
#include "truth_log.hpp"

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

namespace diddy::navigation {

struct PictureRun {
    std::vector<TruthPoint> route;     // the true robot's positions
    std::vector<TruthPoint> contacts;  // where a contact began
    std::optional<map::Box> box;       // the unknown box of the run, if any
    map::WorldPoint goal;
    bool arrived = false;              // within the margin: drawn blue; otherwise magenta
    std::optional<std::array<std::uint8_t, 3>> colour;  // instead: one robot's of a fleet
};

// `scale` image pixels per map cell. Throws std::runtime_error when the file cannot be written.
void write_route_picture(const map::OccupancyGrid& grid, const std::vector<PictureRun>& runs,
                         const std::filesystem::path& png, int scale = 4);

}  // namespace diddy::navigation
