#pragma once
// Loading a map: its YAML (map_yaml.hpp) and its image (map_image.hpp) into an occupancy grid,
// each pixel read by the YAML's rule (pixel_value.hpp). docs/maps.md describes the format.

#include "occupancy_grid.hpp"

#include <filesystem>

namespace diddy::map {

// The grid of the map `yaml` describes; its source() is the image, so that a message about a
// pixel names the file that pixel is in. Throws MapError with the file, the line or the
// pixel, and the fix.
OccupancyGrid load_map(const std::filesystem::path& yaml);

}  // namespace diddy::map
