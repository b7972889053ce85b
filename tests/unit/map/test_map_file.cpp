#include "map_file.hpp"

#include "map_error.hpp"
#include "map_fixtures.hpp"

#include <catch2/catch.hpp>
#include <png.h>

using namespace diddy::map;
using namespace diddy::map::test;
using Catch::Matchers::Contains;

TEST_CASE("map file: the YAML and its image make the grid") {
    const MapFolder folder;
    const OccupancyGrid grid = load_map(folder.yaml);
    CHECK(grid.width() == 3);
    CHECK(grid.height() == 2);
    CHECK(grid.resolution() == 0.5);
    CHECK(grid.origin().x == 1.0);
    CHECK(grid.origin().y == 2.0);
    CHECK(grid.source() == folder.directory.path / "map.pgm");
    CHECK(grid.occupancy_at({1.1, 2.9}) == Occupancy::occupied);  // the black top-left pixel
    CHECK(grid.occupancy_at({2.4, 2.1}) == Occupancy::unknown);   // the gray bottom-right one
    CHECK(grid.occupancy_at({1.6, 2.1}) == Occupancy::free);
}

TEST_CASE("map file: negate turns the same image around") {
    const MapFolder folder(Changes{{"negate", "1"}});
    const OccupancyGrid grid = load_map(folder.yaml);
    CHECK(grid.occupancy_at({1.1, 2.9}) == Occupancy::free);
    CHECK(grid.occupancy_at({1.6, 2.9}) == Occupancy::occupied);
}

TEST_CASE("map file: a PNG and a PGM of the same pixels give the same grid") {
    const MapFolder pgm;
    const MapFolder png(Changes{{"image", "map.png"}});
    png_image image{};
    image.version = PNG_IMAGE_VERSION;
    image.width = 3;
    image.height = 2;
    image.format = PNG_FORMAT_GRAY;
    std::vector<png_byte> pixels;
    for (const auto& row : kSmallImage) pixels.insert(pixels.end(), row.begin(), row.end());
    REQUIRE(png_image_write_to_file(&image, (png.directory.path / "map.png").c_str(), 0, pixels.data(), 0, nullptr));

    const OccupancyGrid from_pgm = load_map(pgm.yaml);
    const OccupancyGrid from_png = load_map(png.yaml);
    REQUIRE(from_png.width() == from_pgm.width());
    REQUIRE(from_png.height() == from_pgm.height());
    for (int row = 0; row < from_pgm.height(); ++row)
        for (int column = 0; column < from_pgm.width(); ++column) CHECK(from_png.value({column, row}) == from_pgm.value({column, row}));
}

TEST_CASE("map file: a missing image names the YAML's line and the path it looked at") {
    const MapFolder folder(Changes{{"image", "elsewhere.pgm"}});
    CHECK_THROWS_WITH(load_map(folder.yaml),
                      Contains(folder.yaml.string() + ":2: the map image " +
                               (folder.directory.path / "elsewhere.pgm").string() + " does not exist") &&
                          Contains("relative to the YAML's folder"));
}

TEST_CASE("map file: an image of the wrong kind names the image") {
    const MapFolder folder(Changes{{"image", "photo.jpg"}});
    write_file(folder.directory.path / "photo.jpg", "\xff\xd8\xff\xe0");
    CHECK_THROWS_AS(load_map(folder.yaml), MapError);
    CHECK_THROWS_WITH(load_map(folder.yaml), Contains("photo.jpg is neither a PGM"));
}
