// A ray through the map's cells (grid_ray.hpp): the first occupied cell or the map's edge, the
// distance to the face it enters, and that face's angle to the ray.
#include "grid_ray.hpp"
#include "test_world.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

using namespace diddy::map;
using diddy::test::TestWorld;

namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

}  // namespace

TEST_CASE("grid ray: a wall head on is hit at its face, at right angles") {
    const auto grid = TestWorld(10.0, 5.0).wall(3.0, 0.0, 3.2, 5.0).grid();  // its face at x = 3.0
    const auto hit = cast_ray(grid, {1.0, 2.52}, 0.0, 4.0);
    REQUIRE(hit);
    CHECK(hit->distance_m == Approx(2.0));
    CHECK(hit->cos_incidence == Approx(1.0));
    CHECK(hit->cell.column == 60);
    CHECK(grid.occupancy(hit->cell) == Occupancy::occupied);
    CHECK(hit->normal.x == -1.0);  // the face looks back west, at the ray
    CHECK(hit->normal.y == 0.0);
}

TEST_CASE("grid ray: an oblique ray meets the face further on, at its angle to the face's normal") {
    const auto grid = TestWorld(10.0, 5.0).wall(3.0, 0.0, 3.2, 5.0).grid();
    const auto hit = cast_ray(grid, {1.0, 1.0}, 30.0 * kDegree, 4.0);
    REQUIRE(hit);
    CHECK(hit->distance_m == Approx(2.0 / std::cos(30.0 * kDegree)));
    CHECK(hit->cos_incidence == Approx(std::cos(30.0 * kDegree)));
    // Along a horizontal wall's face (its normal along y), the same ray grazes it at 60 degrees.
    const auto floor = TestWorld(10.0, 5.0).wall(0.0, 3.0, 10.0, 3.2).grid();  // its face at y = 3.0
    const auto along = cast_ray(floor, {1.0, 2.0}, 30.0 * kDegree, 4.0);
    REQUIRE(along);
    CHECK(along->distance_m == Approx(2.0));
    CHECK(along->cos_incidence == Approx(std::cos(60.0 * kDegree)));
    CHECK(along->normal.x == 0.0);
    CHECK(along->normal.y == -1.0);  // the face looks south
}

TEST_CASE("grid ray: the map's edge reflects; free space beyond the range gives nothing") {
    const auto grid = TestWorld(5.0, 5.0).grid();
    const auto edge = cast_ray(grid, {2.5, 2.52}, std::numbers::pi, 4.0);  // west
    REQUIRE(edge);
    CHECK(edge->distance_m == Approx(2.5));
    CHECK(grid.occupancy(edge->cell) == Occupancy::outside);
    CHECK_FALSE(cast_ray(grid, {2.5, 2.52}, std::numbers::pi, 2.0));
    // Straight up and down, along the axes.
    REQUIRE(cast_ray(grid, {2.52, 1.0}, std::numbers::pi / 2, 4.0));
    CHECK(cast_ray(grid, {2.52, 1.0}, std::numbers::pi / 2, 4.0)->distance_m == Approx(4.0));
    CHECK(cast_ray(grid, {2.52, 1.0}, -std::numbers::pi / 2, 4.0)->distance_m == Approx(1.0));
    CHECK(cast_ray(grid, {2.52, 1.0}, -std::numbers::pi / 2, 4.0)->normal.y == 1.0);
    CHECK(edge->normal.x == 1.0);
}

TEST_CASE("grid ray: a ray from inside a wall is at it, distance 0") {
    const auto grid = TestWorld(5.0, 5.0).wall(2.0, 0.0, 3.0, 5.0).grid();
    const auto hit = cast_ray(grid, {2.5, 2.5}, 0.0, 4.0);
    REQUIRE(hit);
    CHECK(hit->distance_m == 0.0);
    CHECK(hit->normal.x == 0.0);  // no face crossed: no normal
    CHECK(hit->normal.y == 0.0);
}
