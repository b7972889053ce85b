#pragma once
// Netpbm's grayscale images: binary (P5) and ASCII (P2), any maximum value up to 65535
// (scaled to 0..255), comments in the header. map_saver writes P5.

#include "map_image.hpp"

#include <string>

namespace diddy::map {

// `bytes` begins with "P5" or "P2". Throws MapError naming `name` for a bad header or missing
// pixels.
MapImage decode_pgm(const std::string& bytes, const std::string& name);

}  // namespace diddy::map
