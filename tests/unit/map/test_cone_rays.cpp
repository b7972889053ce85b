// A range sensor's cone as a fan of rays (cone_rays.hpp): enough rays that none passes a cell,
// from one edge of the cone to the other.
#include "cone_rays.hpp"

#include <catch2/catch.hpp>

#include <numbers>

using namespace diddy::map;

namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

}  // namespace

TEST_CASE("cone rays: 22 across an HC-SR04's cone on 5 cm cells, so none passes a cell within 4 m") {
    CHECK(rays_across_cone(15.0, 4.0, 0.05) == 22);
    const double gap_at_max_range = 15.0 * kDegree / (22 - 1) * 4.0;
    CHECK(gap_at_max_range < 0.05);
    CHECK(rays_across_cone(15.0, 4.0, 0.01) == 106);
    CHECK(rays_across_cone(0.0, 4.0, 0.05) == 2);         // at least the two edges
    CHECK(rays_across_cone(15.0, 4.0, 1e-9) == 4096);     // at most
}

TEST_CASE("cone rays: the directions run evenly from one edge of the cone to the other") {
    const auto directions = cone_ray_directions(90.0 * kDegree, 15.0, 4);
    REQUIRE(directions.size() == 4);
    CHECK(directions.front() == Approx(82.5 * kDegree));
    CHECK(directions[1] == Approx(87.5 * kDegree));
    CHECK(directions[2] == Approx(92.5 * kDegree));
    CHECK(directions.back() == Approx(97.5 * kDegree));
}
