// The limit loop (bench/limit) drives the thesis's prototype run as the lockstep host does:
// config/prototype-run.toml's values, the same components' logic in one thread. Not a timing
// test: it checks where the robot ends and in how much robot time.
#include "limit_loop.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>

using diddy::limit::limit_settings_from_file;
using diddy::limit::run_limit;

TEST_CASE("the limit loop drives the prototype run to its destination in the lockstep run's robot time",
          "[limit]") {
    const auto settings = limit_settings_from_file(PROTOTYPE_CONFIG);
    CHECK_FALSE(settings.pathfinder.whiteboard);  // direct, whatever the file says
    const auto run = run_limit(settings, true);
    REQUIRE(run.arrived);
    const double margin = settings.pathfinder.logic.navigation.destination_margin_m;
    CHECK(std::abs(run.truth_x - settings.destination_x) <= margin);
    CHECK(std::abs(run.truth_y - settings.destination_y) <= margin);
    CHECK(std::hypot(run.estimate_x - settings.destination_x, run.estimate_y - settings.destination_y) <= 0.10);
    // The lockstep run (README, bench/README.md) arrives after 49.6 s of robot time.
    CHECK(run.sim_s == Approx(49.6).margin(1.0));
    CHECK(run.step_ns.size() == static_cast<std::size_t>(run.steps));
    CHECK(run.stepped_s == Approx(run.steps * 0.01));
}

TEST_CASE("the limit loop gives the same run every time", "[limit]") {
    const auto settings = limit_settings_from_file(PROTOTYPE_CONFIG);
    const auto first = run_limit(settings);
    const auto second = run_limit(settings);
    CHECK(first.steps == second.steps);
    CHECK(first.sim_s == second.sim_s);
    CHECK(first.truth_x == second.truth_x);
    CHECK(first.estimate_y == second.estimate_y);
    CHECK(first.step_ns.empty());  // not asked for
}

TEST_CASE("the limit loop refuses a config it would not run as written", "[limit]") {
    CHECK_THROWS_AS(limit_settings_from_file("/nonexistent/prototype-run.toml"), std::invalid_argument);
}
