#pragma once
// PNG map images through libpng: any colour type and depth, reduced to 8 bits; a colour
// pixel's lightness is its channels' average (as map_server takes it), and the alpha channel
// (or a tRNS chunk) its opacity, which the scale mode reads.

#include "map_image.hpp"

#include <string>

namespace diddy::map {

inline constexpr char kPngSignature[] = "\x89PNG\r\n\x1a\n";

// `bytes` begins with the PNG signature. Throws MapError naming `name` when libpng cannot
// read it (its message included).
MapImage decode_png(const std::string& bytes, const std::string& name);

}  // namespace diddy::map
