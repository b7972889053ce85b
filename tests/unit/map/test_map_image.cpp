#include "map_image.hpp"

#include "map_error.hpp"
#include "map_fixtures.hpp"

#include <catch2/catch.hpp>
#include <png.h>

using namespace diddy::map;
using namespace diddy::map::test;
using Catch::Matchers::Contains;

namespace {

// A PNG of these pixels through libpng, in one of its formats (PNG_FORMAT_GRAY, _RGB, ...).
std::string png_of(const std::vector<png_byte>& pixels, int width, int height, png_uint_32 format) {
    png_image png{};
    png.version = PNG_IMAGE_VERSION;
    png.width = width;
    png.height = height;
    png.format = format;
    png_alloc_size_t size = 0;
    REQUIRE(png_image_write_get_memory_size(png, size, 0, pixels.data(), 0, nullptr));
    std::string bytes(size, '\0');
    REQUIRE(png_image_write_to_memory(&png, bytes.data(), &size, 0, pixels.data(), 0, nullptr));
    bytes.resize(size);
    return bytes;
}

}  // namespace

TEST_CASE("map image: a binary PGM, row 0 at the top") {
    const MapImage image = decode_map_image(pgm_p5(kSmallImage), "small.pgm");
    CHECK(image.width == 3);
    CHECK(image.height == 2);
    CHECK(image.lightness == std::vector<std::uint8_t>{0, 254, 254, 254, 254, 205});
    CHECK(image.alpha == std::vector<std::uint8_t>(6, 255));
}

TEST_CASE("map image: an ASCII PGM with comments and another maximum value, scaled to 0..255") {
    const MapImage image = decode_map_image("P2\n# a comment\n3 2 # inline\n15\n0 15 15\n15 15 5\n", "small.pgm");
    CHECK(image.lightness == std::vector<std::uint8_t>{0, 255, 255, 255, 255, 85});
}

TEST_CASE("map image: a 16-bit binary PGM, its samples big-endian") {
    const std::string bytes = std::string("P5 2 1 65535\n") + '\x00' + '\x00' + '\xff' + '\xff';
    CHECK(decode_map_image(bytes, "deep.pgm").lightness == std::vector<std::uint8_t>{0, 255});
}

TEST_CASE("map image: PNG gray, gray with alpha, and colour (channels averaged)") {
    SECTION("gray") {
        const MapImage image = decode_map_image(png_of({0, 254, 254, 254, 254, 205}, 3, 2, PNG_FORMAT_GRAY), "a.png");
        CHECK(image.width == 3);
        CHECK(image.height == 2);
        CHECK(image.lightness == decode_map_image(pgm_p5(kSmallImage), "a.pgm").lightness);
        CHECK(image.alpha == std::vector<std::uint8_t>(6, 255));
    }
    SECTION("gray and alpha") {
        const MapImage image = decode_map_image(png_of({10, 255, 200, 0}, 2, 1, PNG_FORMAT_GA), "a.png");
        CHECK(image.lightness == std::vector<std::uint8_t>{10, 200});
        CHECK(image.alpha == std::vector<std::uint8_t>{255, 0});
    }
    SECTION("colour") {
        const MapImage image = decode_map_image(png_of({255, 0, 0, 30, 60, 90}, 2, 1, PNG_FORMAT_RGB), "a.png");
        CHECK(image.lightness == std::vector<std::uint8_t>{85, 60});
    }
}

TEST_CASE("map image: an image of another kind is refused with the fix") {
    CHECK_THROWS_WITH(decode_map_image("\xff\xd8\xff\xe0 a JPEG", "photo.jpg"),
                      Contains("photo.jpg is neither a PGM (P5 or P2) nor a PNG") && Contains("save it as PGM or PNG"));
    CHECK_THROWS_WITH(decode_map_image("P6\n1 1\n255\nabc", "colour.ppm"), Contains("colour.ppm is neither"));
}

TEST_CASE("map image: a PGM cut short says how many pixels it has") {
    std::string bytes = pgm_p5(kSmallImage);
    bytes.resize(bytes.size() - 2);
    CHECK_THROWS_WITH(decode_map_image(bytes, "short.pgm"),
                      Contains("short.pgm is not a valid PGM: it ends after 4 of its 6 pixels"));
    CHECK_THROWS_WITH(decode_map_image("P2 2 1 255 7", "short.pgm"), Contains("no pixel value"));
    CHECK_THROWS_WITH(decode_map_image("P5 2 x 255 ", "bad.pgm"), Contains("no height"));
    CHECK_THROWS_WITH(decode_map_image("P5 2 1 0 ab", "bad.pgm"), Contains("maximum value 0"));
}

TEST_CASE("map image: a damaged PNG is refused with libpng's reason") {
    std::string bytes = png_of({0, 254, 254, 254, 254, 205}, 3, 2, PNG_FORMAT_GRAY);
    bytes.resize(bytes.size() / 2);
    CHECK_THROWS_WITH(decode_map_image(bytes, "broken.png"), Contains("broken.png is not a readable PNG"));
}

TEST_CASE("map image: a missing file names the file") {
    TemporaryDirectory directory;
    CHECK_THROWS_WITH(read_map_image(directory.path / "none.pgm"),
                      Contains("cannot read the map image " + (directory.path / "none.pgm").string()));
    CHECK(read_map_image(write_file(directory.path / "fine.pgm", pgm_p5(kSmallImage))).width == 3);
}
