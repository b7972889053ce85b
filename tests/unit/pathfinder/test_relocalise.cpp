// An estimate off the map (relocalise.hpp): readings refused in a row on two sensors, most of one's
// further than the map's wall, widen the position's uncertainty a step per refusal; what refusals
// of a box or another robot give (nearer, or on one sensor) leaves it as sure as it was.
#include "relocalise.hpp"

#include <catch2/catch.hpp>

using namespace diddy::pathfinder;

namespace {

constexpr double kVariance = 1e-4;  // a position sure to 1 cm
constexpr double kStep2 = 0.02 * 0.02;

double refuse(RelocaliseWatch& watch, int times, RangeFix fix, const std::string& sensor,
              const RelocaliseSettings& settings = {}) {
    double widened = 0.0;
    for (int i = 0; i < times; ++i) widened += watch.observe(fix, sensor, kVariance + widened, settings);
    return widened;
}

}  // namespace

TEST_CASE("relocalise: something nearer than the map on every sensor, or one sensor's refusals, widen nothing") {
    RelocaliseWatch robots_around;
    CHECK(refuse(robots_around, 50, RangeFix::refused, "front") == 0.0);
    CHECK(refuse(robots_around, 50, RangeFix::refused, "rear") == 0.0);
    CHECK_FALSE(robots_around.lost());
    // Further than the map on one sensor alone: a wall the map has and the world lacks, an open door.
    RelocaliseWatch door;
    CHECK(refuse(door, 50, RangeFix::contradicts, "left") == 0.0);
    CHECK(refuse(door, 7, RangeFix::refused, "right") == 0.0);  // not yet 8 in a row
    CHECK_FALSE(door.lost());
    // A box ahead seen by two sensors, one long echo among them: noise, not a shove.
    RelocaliseWatch box;
    CHECK(refuse(box, 9, RangeFix::refused, "front") == 0.0);
    CHECK(refuse(box, 1, RangeFix::contradicts, "left") == 0.0);
    CHECK(refuse(box, 9, RangeFix::refused, "left") == 0.0);
    CHECK_FALSE(box.lost());
}

TEST_CASE("relocalise: two sensors refused in a row, most of one's further than the map: each refusal widens, up to the limit") {
    RelocaliseWatch watch;
    CHECK(refuse(watch, 8, RangeFix::refused, "left") == 0.0);
    CHECK(refuse(watch, 7, RangeFix::contradicts, "right") == 0.0);
    // The right sensor's eighth: lost, and from now on each refusal of the two widens by a step.
    CHECK(watch.observe(RangeFix::contradicts, "right", kVariance, {}) == Approx(kStep2));
    CHECK(watch.lost());
    CHECK(watch.observe(RangeFix::refused, "left", kVariance, {}) == Approx(kStep2));
    // A third sensor's readings that say nothing, or are used, neither end it nor widen.
    CHECK(watch.observe(RangeFix::no_echo, "front", kVariance, {}) == 0.0);
    CHECK(watch.observe(RangeFix::used, "front", kVariance, {}) == 0.0);
    CHECK(watch.lost());
    // Near the limit (0.2 m) it stops there.
    constexpr double kLimit2 = 0.2 * 0.2;
    CHECK(watch.observe(RangeFix::refused, "left", kLimit2 - 1e-5, {}) == Approx(1e-5));
    CHECK(watch.observe(RangeFix::refused, "left", kLimit2, {}) == 0.0);
    // One of the two sensors' readings used: the walls place it again.
    CHECK(watch.observe(RangeFix::used, "left", kVariance, {}) == 0.0);
    CHECK_FALSE(watch.lost());
    CHECK(watch.observe(RangeFix::contradicts, "right", kVariance, {}) == 0.0);
}

TEST_CASE("relocalise: after_refusals = 0 never widens; a used reading starts that sensor's count again") {
    RelocaliseSettings never;
    never.after_refusals = 0;
    RelocaliseWatch off;
    CHECK(refuse(off, 100, RangeFix::contradicts, "left", never) == 0.0);
    CHECK(refuse(off, 100, RangeFix::contradicts, "right", never) == 0.0);
    CHECK_FALSE(off.lost());

    RelocaliseWatch watch;
    refuse(watch, 8, RangeFix::contradicts, "left");
    refuse(watch, 7, RangeFix::refused, "right");
    CHECK(watch.observe(RangeFix::used, "right", kVariance, {}) == 0.0);
    CHECK(refuse(watch, 7, RangeFix::refused, "right") == 0.0);  // 7 since its last used
    CHECK(watch.observe(RangeFix::refused, "right", kVariance, {}) == Approx(kStep2));
}
