#include "map_yaml.hpp"

#include "map_error.hpp"
#include "map_fixtures.hpp"

#include <catch2/catch.hpp>

using namespace diddy::map;
using namespace diddy::map::test;
using Catch::Matchers::Contains;

namespace {

// The message read_map_yaml throws for a map.yaml with these changes, "" when it throws none.
std::string error_of(const Changes& changes) {
    const MapFolder folder(changes);
    try {
        read_map_yaml(folder.yaml);
    } catch (const MapError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST_CASE("map yaml: map_saver's keys, the image relative to the YAML's folder") {
    const MapFolder folder;
    const MapDescription map = read_map_yaml(folder.yaml);
    CHECK(map.image == folder.directory.path / "map.pgm");
    CHECK(map.image_line == 2);
    CHECK(map.resolution == 0.5);
    CHECK(map.origin.x == 1.0);
    CHECK(map.origin.y == 2.0);
    CHECK(map.pixel_rule.mode == MapMode::trinary);
    CHECK_FALSE(map.pixel_rule.negate);
    CHECK(map.pixel_rule.occupied_thresh == 0.65);
    CHECK(map.pixel_rule.free_thresh == 0.196);
}

TEST_CASE("map yaml: an absolute image path is kept; mode defaults to trinary; negate may be a bool") {
    const MapFolder folder(Changes{{"image", "/somewhere/else.png"}, {"mode", ""}, {"negate", "true"}});
    const MapDescription map = read_map_yaml(folder.yaml);
    CHECK(map.image == "/somewhere/else.png");
    CHECK(map.pixel_rule.mode == MapMode::trinary);
    CHECK(map.pixel_rule.negate);
    CHECK(read_map_yaml(MapFolder(Changes{{"negate", "1"}, {"mode", "scale"}}).yaml).pixel_rule.negate);
    CHECK(read_map_yaml(MapFolder(Changes{{"mode", "raw"}}).yaml).pixel_rule.mode == MapMode::raw);
}

TEST_CASE("map yaml: a missing file says so and where the shipped maps are") {
    TemporaryDirectory directory;
    const auto missing = directory.path / "nowhere.yaml";
    CHECK_THROWS_WITH(read_map_yaml(missing),
                      Contains("map file " + missing.string() + " not found") && Contains("maps/arena.yaml"));
}

TEST_CASE("map yaml: a syntax error names the line") {
    TemporaryDirectory directory;
    const auto yaml = write_file(directory.path / "broken.yaml", "image: map.pgm\nresolution: 0.05\norigin: [0, 0, 0]]\nnegate: 0\n");
    CHECK_THROWS_WITH(read_map_yaml(yaml), Contains(yaml.string() + ":3: not valid YAML"));
}

TEST_CASE("map yaml: a file that is not a mapping of keys") {
    TemporaryDirectory directory;
    const auto yaml = write_file(directory.path / "list.yaml", "- image\n- resolution\n");
    CHECK_THROWS_WITH(read_map_yaml(yaml), Contains("a map's YAML is a mapping of keys"));
}

TEST_CASE("map yaml: every required key, missing, is named with an example") {
    for (const char* key : {"image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh"}) {
        INFO(key);
        CHECK_THAT(error_of({{key, ""}}), Contains("map.yaml: the key '" + std::string(key) + "' is missing: add it, e.g. '" + key + ":"));
    }
}

TEST_CASE("map yaml: a key of the wrong type names its line and what it must be") {
    CHECK_THAT(error_of({{"resolution", "fine"}}), Contains("map.yaml:4: resolution must be a number, not 'fine'"));
    CHECK_THAT(error_of({{"resolution", "[1, 2]"}}), Contains("map.yaml:4: resolution must be a number, not a list"));
    CHECK_THAT(error_of({{"origin", "[1.0, 2.0]"}}), Contains("map.yaml:5: origin must be a list [x, y, yaw]"));
    CHECK_THAT(error_of({{"origin", "[1.0, north, 0]"}}), Contains("map.yaml:5: origin's y must be a number, not 'north'"));
    CHECK_THAT(error_of({{"negate", "2"}}), Contains("map.yaml:6: negate must be 0 or 1, not '2'"));
    CHECK_THAT(error_of({{"mode", "ternary"}}), Contains("map.yaml:3: mode must be trinary, scale or raw, not 'ternary'"));
    CHECK_THAT(error_of({{"image", "{a: b}"}}), Contains("map.yaml:2: image must be a file name, not a mapping"));
    CHECK_THAT(error_of({{"free_thresh", ".nan"}}), Contains("map.yaml:8: free_thresh must be a number"));
}

TEST_CASE("map yaml: a resolution of 0 or below is refused") {
    CHECK_THAT(error_of({{"resolution", "0"}}), Contains("map.yaml:4: resolution must be above 0 (metres per pixel), not 0"));
    CHECK_THAT(error_of({{"resolution", "-0.05"}}), Contains("not -0.05"));
}

TEST_CASE("map yaml: thresholds outside 0..1 or out of order are refused") {
    CHECK_THAT(error_of({{"occupied_thresh", "65"}}), Contains("map.yaml:7: occupied_thresh is 65, outside 0..1"));
    CHECK_THAT(error_of({{"free_thresh", "-0.1"}}), Contains("map.yaml:8: free_thresh is -0.1, outside 0..1"));
    CHECK_THAT(error_of({{"free_thresh", "0.65"}, {"occupied_thresh", "0.196"}}),
               Contains("map.yaml:8: free_thresh (0.65) must be below occupied_thresh (0.196): swap them"));
    CHECK_THAT(error_of({{"free_thresh", "0.5"}, {"occupied_thresh", "0.5"}}), Contains("must be below"));
}

TEST_CASE("map yaml: a rotated origin is refused: diddy does not rotate maps") {
    CHECK_THAT(error_of({{"origin", "[0.0, 0.0, 1.57]"}}),
               Contains("map.yaml:5: origin's yaw must be 0: diddy does not rotate maps"));
    CHECK(error_of({{"origin", "[-10, -10.5, 0]"}}).empty());
}
