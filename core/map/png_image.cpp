#include "png_image.hpp"

#include "map_error.hpp"

#include <png.h>

#include <cmath>
#include <memory>
#include <vector>

namespace diddy::map {

MapImage decode_png(const std::string& bytes, const std::string& name) {
    // libpng's simplified API: it reports failures in `warning_or_error` and `message`
    // instead of longjmp, and frees its state with png_image_free.
    png_image png{};
    png.version = PNG_IMAGE_VERSION;
    const auto fail = [&](const std::string& what) {
        const std::string message = png.message;
        png_image_free(&png);
        throw MapError("the map image " + name + " is not a readable PNG (" + what + ": " + message +
                       "): save it again from an image editor as PNG (or PGM)");
    };
    if (!png_image_begin_read_from_memory(&png, bytes.data(), bytes.size())) fail("its header");
    // 8-bit RGBA whatever the file holds; averaging the channels here keeps map_server's
    // gray (libpng's own colour-to-gray would weight them by luminance).
    png.format = PNG_FORMAT_RGBA;
    if (static_cast<std::size_t>(png.width) * png.height > (std::size_t{1} << 28)) {
        png_image_free(&png);
        throw MapError("the map image " + name + " has more pixels than a map may have (" +
                       std::to_string(png.width) + " x " + std::to_string(png.height) + ")");
    }
    std::vector<png_byte> rgba(PNG_IMAGE_SIZE(png));
    if (!png_image_finish_read(&png, nullptr, rgba.data(), 0, nullptr)) fail("its pixels");

    MapImage image;
    image.width = static_cast<int>(png.width);
    image.height = static_cast<int>(png.height);
    const std::size_t pixels = static_cast<std::size_t>(png.width) * png.height;
    image.lightness.resize(pixels);
    image.alpha.resize(pixels);
    for (std::size_t i = 0; i < pixels; ++i) {
        const png_byte* pixel = &rgba[4 * i];
        image.lightness[i] = static_cast<std::uint8_t>(std::lround((pixel[0] + pixel[1] + pixel[2]) / 3.0));
        image.alpha[i] = pixel[3];
    }
    png_image_free(&png);
    return image;
}

}  // namespace diddy::map
