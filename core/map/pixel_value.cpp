#include "pixel_value.hpp"

#include "occupancy_grid.hpp"

#include <cmath>

namespace diddy::map {

std::optional<MapMode> map_mode_from_name(const std::string& name) {
    if (name == "trinary") return MapMode::trinary;
    if (name == "scale") return MapMode::scale;
    if (name == "raw") return MapMode::raw;
    return std::nullopt;
}

std::int8_t cell_value(std::uint8_t lightness, std::uint8_t alpha, const PixelRule& rule) {
    if (rule.mode == MapMode::raw) return lightness <= kOccupiedValue ? static_cast<std::int8_t>(lightness) : kUnknownValue;
    if (rule.mode == MapMode::scale && alpha < 255) return kUnknownValue;

    // One division each way, so that a pixel whose p is a threshold's value (51 of 255 = 0.2)
    // meets that threshold exactly, as the fraction it is.
    const double p = (rule.negate ? lightness : 255 - lightness) / 255.0;
    // Both ends strict, as map_server compares: a pixel exactly at a threshold is in between.
    if (p > rule.occupied_thresh) return kOccupiedValue;
    if (p < rule.free_thresh) return kFreeValue;
    if (rule.mode == MapMode::trinary) return kUnknownValue;
    const double fraction = (p - rule.free_thresh) / (rule.occupied_thresh - rule.free_thresh);
    return static_cast<std::int8_t>(std::lround(fraction * kOccupiedValue));
}

}  // namespace diddy::map
