#pragma once
// A map's image as map_server sees it: one lightness (0 black .. 255 white, a colour pixel's
// channels averaged) and one opacity per pixel, row 0 at the top. It reads binary and ASCII
// PGM (P5, P2) and PNG of any colour type; the kind comes from the file's first bytes, not its
// name.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace diddy::map {

struct MapImage {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> lightness;  // row after row from the top
    std::vector<std::uint8_t> alpha;      // the same layout; 255 where the image has no alpha
};

// Throws MapError naming the file when it is missing or unreadable, is neither PGM nor PNG,
// or is cut short or damaged.
MapImage read_map_image(const std::filesystem::path& path);

// The same for an image already in memory; `name` is the file's name for messages.
MapImage decode_map_image(const std::string& bytes, const std::string& name);

}  // namespace diddy::map
