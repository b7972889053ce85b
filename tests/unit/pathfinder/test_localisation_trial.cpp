// Localisation against the map, closed loop: the warehouse round (bench/navigation's
// warehouse_round.hpp: 30 m on realistic sensors with four HC-SR04s, in-process in lockstep),
// once holding the estimate to the map and once not. Without it the estimate drifts by the
// wheels' and the compass's errors (up to 0.13 m over ten seeds); with it the walls hold it
// (within 0.05 m at every step, 0.01 m at the end, over the same seeds: diddy-nav-bench
// --localisation has the figures).
#include "warehouse_round.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using diddy::navigation::TrialResult;

namespace {

double final_estimate_error_m(const TrialResult& result) {
    return std::hypot(result.true_x - result.estimate_x, result.true_y - result.estimate_y);
}

}  // namespace

TEST_CASE("localisation trial: the walls hold the estimate on a drive round the warehouse; without them it drifts",
          "[localisation]") {
    // Two seeds whose estimates drift by 6 and 13 cm without the map, and arrive all the same.
    for (const uint64_t seed : {2u, 7u}) {
        CAPTURE(seed);
        const TrialResult drifting = diddy::navigation::run_trial(diddy::navigation::warehouse_round(MAPS_DIR, seed, false));
        const TrialResult held = diddy::navigation::run_trial(diddy::navigation::warehouse_round(MAPS_DIR, seed, true));
        REQUIRE(drifting.finished);
        REQUIRE(held.finished);
        CHECK(held.driven_m > 28.0);
        CHECK(held.contacts == 0);
        INFO("the estimate's error: " << drifting.max_estimate_error_m << " m at most without the map, "
                                      << held.max_estimate_error_m << " m with it");
        CHECK(drifting.max_estimate_error_m > 0.055);
        CHECK(held.max_estimate_error_m < 0.04);
        CHECK(final_estimate_error_m(held) < 0.01);
        // Most echoes are walls of the map, as the map has them; a few are refused.
        CHECK(held.range_fixes.used > held.range_readings / 2);
        CHECK(held.range_fixes.refused < held.range_fixes.used / 20);
        CHECK(drifting.range_fixes.used == 0);
    }
}

TEST_CASE("localisation trial: shoved along the cross aisle, the estimate finds the walls again; locked out without it",
          "[localisation]") {
    // 300 s into the drive, west along the cross aisle, a push from another robot it met moves it
    // 13 cm back east, which its wheels never saw: its estimate is as sure of the old place as before.
    diddy::navigation::Shove shove;
    shove.at_s = 300.0;
    shove.dx_m = 0.13;
    auto relocalising = diddy::navigation::warehouse_round(MAPS_DIR, 2, true);
    relocalising.shove = shove;
    auto locked_out = diddy::navigation::warehouse_round(MAPS_DIR, 2, true, "relocalise_after_refusals = 0\n");
    locked_out.shove = shove;
    const TrialResult found = diddy::navigation::run_trial(relocalising);
    const TrialResult lost = diddy::navigation::run_trial(locked_out);
    INFO("the estimate's error from 10 s after the shove: " << found.max_error_after_shove_m << " m relocalising, "
                                                            << lost.max_error_after_shove_m << " m never");
    REQUIRE(found.finished);
    CHECK(found.range_fixes.relocalised >= 1);
    CHECK(found.max_error_after_shove_m < 0.04);
    CHECK(final_estimate_error_m(found) < 0.01);
    CHECK(found.contacts == 0);
    CHECK(lost.range_fixes.relocalised == 0);
    CHECK(lost.max_error_after_shove_m > 0.10);
}

