#include "angles.hpp"

#include <catch2/catch.hpp>

using namespace diddy::pathfinder;

TEST_CASE("optimal bearing: a destination due north east south or west", "[angles]") {
    CHECK(bearing_towards_deg(1, 1, 1, 2) == Approx(0.0));
    CHECK(bearing_towards_deg(1, 1, 2, 1) == Approx(90.0));
    CHECK(bearing_towards_deg(1, 1, 1, 0) == Approx(180.0));
    CHECK(bearing_towards_deg(1, 1, 0, 1) == Approx(270.0));
}

TEST_CASE("optimal bearing: atan2 gets all four quadrants right", "[angles]") {
    // (east, north) offsets from (5, 5)
    CHECK(bearing_towards_deg(5, 5, 6, 6) == Approx(45.0));    // north-east
    CHECK(bearing_towards_deg(5, 5, 6, 4) == Approx(135.0));   // south-east
    CHECK(bearing_towards_deg(5, 5, 4, 4) == Approx(225.0));   // south-west
    CHECK(bearing_towards_deg(5, 5, 4, 6) == Approx(315.0));   // north-west
    // Not only the diagonals: 1 east, 2 north is atan(1/2) east of north.
    CHECK(bearing_towards_deg(5, 5, 6, 7) == Approx(26.56505118));
    CHECK(bearing_towards_deg(5, 5, 6, 3) == Approx(180.0 - 26.56505118));
    CHECK(bearing_towards_deg(5, 5, 4, 3) == Approx(180.0 + 26.56505118));
    CHECK(bearing_towards_deg(5, 5, 4, 7) == Approx(360.0 - 26.56505118));
}

TEST_CASE("optimal bearing of the prototype run is about 30.96 degrees", "[angles]") {
    CHECK(bearing_towards_deg(1.0, 1.0, 2.5, 3.5) == Approx(30.96375653));
}
