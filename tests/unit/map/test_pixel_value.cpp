#include "pixel_value.hpp"

#include "occupancy_grid.hpp"

#include <catch2/catch.hpp>

using namespace diddy::map;

TEST_CASE("pixel value: trinary: black occupied, white free, gray between them unknown") {
    const PixelRule rule;  // map_saver's thresholds: 0.65 and 0.196
    CHECK(cell_value(0, 255, rule) == kOccupiedValue);
    CHECK(cell_value(254, 255, rule) == kFreeValue);  // map_saver's free
    CHECK(cell_value(255, 255, rule) == kFreeValue);
    CHECK(cell_value(205, 255, rule) == kUnknownValue);  // map_saver's unknown
}

TEST_CASE("pixel value: trinary: p = (255 - v) / 255 against the thresholds, both strict") {
    const PixelRule rule{MapMode::trinary, false, 0.6, 0.2};
    CHECK(cell_value(101, 255, rule) == kOccupiedValue);  // p = 0.604
    CHECK(cell_value(102, 255, rule) == kUnknownValue);   // p = 0.6 exactly: not above
    CHECK(cell_value(204, 255, rule) == kUnknownValue);   // p = 0.2 exactly: not below
    CHECK(cell_value(205, 255, rule) == kFreeValue);      // p = 0.196
}

TEST_CASE("pixel value: negate makes white occupied and leaves the thresholds as they are") {
    const PixelRule rule{MapMode::trinary, true, 0.65, 0.196};
    CHECK(cell_value(255, 255, rule) == kOccupiedValue);
    CHECK(cell_value(0, 255, rule) == kFreeValue);
    CHECK(cell_value(128, 255, rule) == kUnknownValue);
}

TEST_CASE("pixel value: trinary ignores the alpha channel") {
    CHECK(cell_value(0, 0, PixelRule{}) == kOccupiedValue);
}

TEST_CASE("pixel value: scale spreads the values between the thresholds and reads transparency as unknown") {
    const PixelRule rule{MapMode::scale, false, 0.8, 0.2};
    CHECK(cell_value(0, 255, rule) == kOccupiedValue);
    CHECK(cell_value(255, 255, rule) == kFreeValue);
    CHECK(cell_value(128, 255, rule) == 50);  // p = 0.498: halfway
    CHECK(cell_value(0, 254, rule) == kUnknownValue);
}

TEST_CASE("pixel value: raw takes the lightness as the value, above 100 unknown") {
    const PixelRule rule{MapMode::raw, true, 0.65, 0.196};  // negate does not apply
    CHECK(cell_value(0, 255, rule) == 0);
    CHECK(cell_value(37, 255, rule) == 37);
    CHECK(cell_value(100, 255, rule) == kOccupiedValue);
    CHECK(cell_value(101, 255, rule) == kUnknownValue);
}

TEST_CASE("pixel value: the modes by name") {
    CHECK(map_mode_from_name("trinary") == MapMode::trinary);
    CHECK(map_mode_from_name("scale") == MapMode::scale);
    CHECK(map_mode_from_name("raw") == MapMode::raw);
    CHECK_FALSE(map_mode_from_name("Trinary"));
}
