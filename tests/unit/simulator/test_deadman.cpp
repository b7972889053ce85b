// The motor board's deadman as the simulator models it, on sim time the test passes.

#include "deadman.hpp"

#include <catch2/catch.hpp>

using diddy::simulator::Deadman;

TEST_CASE("the deadman trips the timeout after the last power, not before, and once per silence") {
    Deadman deadman(250'000);
    CHECK_FALSE(deadman.expires(10'000'000));  // no power yet: nothing to stop
    deadman.power_arrived(1'000'000);
    CHECK_FALSE(deadman.expires(1'249'999));
    CHECK(deadman.expires(1'250'000));
    CHECK(deadman.tripped());
    CHECK_FALSE(deadman.expires(1'260'000));  // the same silence
    CHECK_FALSE(deadman.expires(9'000'000));
    CHECK(deadman.trips() == 1);
}

TEST_CASE("a new power rearms the deadman and the next silence trips it again") {
    Deadman deadman(250'000);
    deadman.power_arrived(0);
    REQUIRE(deadman.expires(300'000));
    deadman.power_arrived(400'000);
    CHECK_FALSE(deadman.tripped());
    CHECK_FALSE(deadman.expires(649'999));
    deadman.power_arrived(600'000);  // fed in time: counts from here
    CHECK_FALSE(deadman.expires(849'999));
    CHECK(deadman.expires(850'000));
    CHECK(deadman.trips() == 2);
}
