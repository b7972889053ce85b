// The pathfinder's claim about the last waypoint it reached (physical_state_t.arrival_*): for
// the command that queued it, known or not, and kept across a reload. diddy-ctl goto --wait
// believes an arrival only from it.
#include "pathfinder.hpp"
#include "readings.hpp"

#include <catch2/catch.hpp>

using namespace diddy::pathfinder;
using Catch::Matchers::Contains;

namespace {

// One group at `utime` facing east, standing: the robot starts at (1, 1).
std::vector<ProcessedGroup> group(Pathfinder& pathfinder, int64_t utime) {
    pathfinder.on_measurement(test::accelerometer(utime, 0.0), utime);
    return pathfinder.on_measurement(test::magnetometer(utime, 90.0), utime).processed;
}

}  // namespace

TEST_CASE("arrival claim: none until a waypoint is reached, then for the command that queued it", "[arrival]") {
    Pathfinder pathfinder(PathfinderSettings{});
    REQUIRE(pathfinder.on_command({route_action::go_to, 5.0, 5.0, 41}).outcome.accepted);
    auto processed = group(pathfinder, 1'000'000);
    REQUIRE(processed.size() == 1);
    CHECK_FALSE(processed[0].state.arrival.has_value());  // on its way

    REQUIRE(pathfinder.on_command({route_action::go_to, 1.0, 1.0, 42}).outcome.accepted);
    processed = group(pathfinder, 1'010'000);
    REQUIRE(processed.size() == 1);
    REQUIRE(processed[0].state.arrival.has_value());
    CHECK(*processed[0].state.arrival == ArrivalClaim{42, true, ""});
    // Later states carry it on, so a sender that missed one still hears it.
    CHECK(pathfinder.stopped_state(1'020'000).arrival == processed[0].state.arrival);
}

TEST_CASE("arrival claim: an appended waypoint is claimed for its own command", "[arrival]") {
    Pathfinder pathfinder(PathfinderSettings{});
    REQUIRE(pathfinder.on_command({route_action::go_to, 1.0, 1.0, 7}).outcome.accepted);
    REQUIRE(pathfinder.on_command({route_action::append, 1.05, 1.0, 8}).outcome.accepted);
    const auto processed = group(pathfinder, 1'000'000);
    REQUIRE(processed.size() == 1);
    REQUIRE(processed[0].decision.reached.size() == 2);
    CHECK(processed[0].state.arrival->request_id == 8);
}

TEST_CASE("arrival claim: not known when the position is too uncertain, with the reason", "[arrival]") {
    PathfinderSettings settings;
    settings.estimator.kind = EstimatorKind::fused;
    settings.estimator.fused.start_position_sd_m = 0.5;  // far wider than the 0.10 m margin
    Pathfinder pathfinder(settings);
    REQUIRE(pathfinder.on_command({route_action::go_to, 1.0, 1.0, 9}).outcome.accepted);
    const auto processed = group(pathfinder, 1'000'000);
    REQUIRE(processed.size() == 1);
    REQUIRE(processed[0].decision.uncertain);
    const auto& claim = processed[0].state.arrival;
    REQUIRE(claim.has_value());
    CHECK(claim->request_id == 9);
    CHECK_FALSE(claim->known);
    CHECK_THAT(claim->problem, Contains("cannot know it arrived") && Contains("destination_margin_m 0.1"));
}

TEST_CASE("arrival claim: a reload keeps it, and the route's request ids", "[arrival][saved state]") {
    Pathfinder original(PathfinderSettings{});
    REQUIRE(original.on_command({route_action::go_to, 1.0, 1.0, 11}).outcome.accepted);
    REQUIRE(group(original, 1'000'000).size() == 1);
    REQUIRE(original.on_command({route_action::append, 3.0, 3.0, 12}).outcome.accepted);

    Pathfinder reloaded(PathfinderSettings{});
    REQUIRE(reloaded.restore(saved_state_from_json(to_json(original.save()))).empty());
    CHECK(reloaded.arrival() == original.arrival());
    REQUIRE(reloaded.route().destination().has_value());
    CHECK(reloaded.route().destination()->request_id == 12);
}
