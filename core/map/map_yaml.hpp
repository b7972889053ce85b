#pragma once
// A map's YAML file in the ROS map_server convention, which Nav2's map_saver writes:
//
//   image: room.pgm            # the image, relative to this file's folder (or absolute)
//   resolution: 0.05           # metres per pixel
//   origin: [0.0, 0.0, 0.0]    # the bottom-left pixel's corner in the world: x, y, yaw
//   negate: 0                  # 1: white is occupied
//   occupied_thresh: 0.65
//   free_thresh: 0.196
//   mode: trinary              # optional: trinary (the default), scale or raw
//
// Keys beyond these are ignored, as map_server ignores them. diddy does not rotate maps: a yaw
// other than 0 is refused.

#include "occupancy_grid.hpp"
#include "pixel_value.hpp"

#include <filesystem>

namespace diddy::map {

struct MapDescription {
    std::filesystem::path yaml;   // the file it was read from
    std::filesystem::path image;  // resolved against the YAML's folder
    int image_line = 0;           // the image key's line in the YAML, for messages
    double resolution = 0.0;
    WorldPoint origin;
    PixelRule pixel_rule;
};

// Throws MapError naming the file and, where there is one, the line (FILE:LINE: ...) with the
// fix: a missing or unparsable file, a key missing or of the wrong type, a resolution <= 0,
// thresholds outside [0, 1] or out of order, an unknown mode, a rotated origin.
MapDescription read_map_yaml(const std::filesystem::path& yaml);

}  // namespace diddy::map
