#include "map_image.hpp"

#include "map_error.hpp"
#include "pgm_image.hpp"
#include "png_image.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace diddy::map {

MapImage read_map_image(const std::filesystem::path& path) {
    std::ifstream file(path, std::ios::binary);
    if (!file) {
        throw MapError("cannot read the map image " + path.string() + ": " + std::strerror(errno) +
                       ": check the image key of the map's YAML (relative to the YAML's folder) and the file's permissions");
    }
    std::ostringstream bytes;
    bytes << file.rdbuf();
    if (file.bad()) throw MapError("cannot read the map image " + path.string() + ": a read error");
    return decode_map_image(bytes.str(), path.string());
}

MapImage decode_map_image(const std::string& bytes, const std::string& name) {
    if (bytes.rfind("P5", 0) == 0 || bytes.rfind("P2", 0) == 0) return decode_pgm(bytes, name);
    if (bytes.rfind(kPngSignature, 0) == 0) return decode_png(bytes, name);
    std::string start;
    for (char c : bytes.substr(0, 4)) start += (c >= 0x20 && c < 0x7f) ? c : '.';
    throw MapError("the map image " + name + " is neither a PGM (P5 or P2) nor a PNG (it begins \"" + start +
                   "\"): save it as PGM or PNG from an image editor, 8-bit grayscale");
}

}  // namespace diddy::map
