// The SDK's one bearing wrap (diddy/bearing.hpp), which the magnetometer, the pathfinder
// and the simulator all use.

#include <diddy/bearing.hpp>

#include <catch2/catch.hpp>

using diddy::wrap_bearing_deg;
using diddy::wrap_turn_deg;

TEST_CASE("bearings wrap into 0 up to 360", "[bearing]") {
    CHECK(wrap_bearing_deg(0.0) == 0.0);
    CHECK(wrap_bearing_deg(359.5) == 359.5);
    CHECK(wrap_bearing_deg(360.0) == 0.0);
    CHECK(wrap_bearing_deg(370.0) == Approx(10.0));
    CHECK(wrap_bearing_deg(-10.0) == Approx(350.0));
    CHECK(wrap_bearing_deg(-720.5) == Approx(359.5));
    // A hair below 0 must not round up to 360.
    const double tiny = wrap_bearing_deg(-1e-17);
    CHECK(tiny >= 0.0);
    CHECK(tiny < 360.0);
}

TEST_CASE("turns wrap into -180 exclusive up to 180 inclusive", "[bearing]") {
    CHECK(wrap_turn_deg(10.0) == Approx(10.0));
    CHECK(wrap_turn_deg(-10.0) == Approx(-10.0));
    CHECK(wrap_turn_deg(200.0) == Approx(-160.0));
    CHECK(wrap_turn_deg(-200.0) == Approx(160.0));
    CHECK(wrap_turn_deg(180.0) == Approx(180.0));
    CHECK(wrap_turn_deg(-180.0) == Approx(180.0));
    CHECK(wrap_turn_deg(10.0 - 350.0) == Approx(20.0));   // from 350 to 10: 20 to the right
    CHECK(wrap_turn_deg(350.0 - 10.0) == Approx(-20.0));  // from 10 to 350: 20 to the left
}

TEST_CASE("bearings of whole turns and negative angles land where a compass shows them", "[bearing]") {
    CHECK(wrap_bearing_deg(-90.0) == 270.0);
    CHECK(wrap_bearing_deg(725.0) == 5.0);
    CHECK(wrap_bearing_deg(-1e-17) == 0.0);  // not 360: the guard the magnetometer's own wrap lacked
}
