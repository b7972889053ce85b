#pragma once
// How a pixel of a map's image becomes a cell's occupancy, as ROS's map_server (and Nav2's)
// reads it: the pixel's lightness v (0 black .. 255 white) gives p = (255 - v) / 255, or
// v / 255 with `negate`; then the mode decides:
//   trinary (the default): occupied (100) above occupied_thresh, free (0) below free_thresh,
//                          unknown (-1) in between;
//   scale: the same ends, the values in between spread over 0..100, and a pixel that is not
//          fully opaque unknown;
//   raw:   the lightness itself is the value, 0..100; above 100 unknown (negate unused).

#include <cstdint>
#include <optional>
#include <string>

namespace diddy::map {

enum class MapMode { trinary, scale, raw };

// "trinary", "scale", "raw", or nullopt for anything else.
std::optional<MapMode> map_mode_from_name(const std::string& name);

struct PixelRule {
    MapMode mode = MapMode::trinary;
    bool negate = false;
    double occupied_thresh = 0.65;  // map_server's usual values
    double free_thresh = 0.196;
};

// The cell value (-1, 0..100) of a pixel of lightness `lightness` and opacity `alpha`
// (255 opaque).
std::int8_t cell_value(std::uint8_t lightness, std::uint8_t alpha, const PixelRule& rule);

}  // namespace diddy::map
