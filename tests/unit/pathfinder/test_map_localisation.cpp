// Localisation against the map: what a range sensor should read where the estimate stands
// (expected_range.hpp), the fused estimator's update with it, and the pathfinder applying each
// reading after its sensor group, whatever came first (map_localisation.hpp).
#include "expected_range.hpp"
#include "fused_estimator.hpp"
#include "map_localisation.hpp"
#include "pathfinder.hpp"
#include "readings.hpp"
#include "test_world.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <numbers>

using namespace diddy::pathfinder;
using diddy::test::TestWorld;

namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

RangeMeasurement front_sensor(double range_m = 0.0) { return {range_m, true, 0.12, 0.0, 0.0, 15.0}; }

// A wall whose west face is at x = 3.0, across the whole map.
diddy::map::OccupancyGrid east_wall() { return TestWorld(10.0, 5.0).wall(3.0, 0.0, 3.2, 5.0).grid(); }

double expected_m(const diddy::map::OccupancyGrid& map, const Estimate& pose, const RangeMeasurement& sensor,
                  const ExpectedRangeSettings& settings = {}) {
    const auto expected = expected_range(map, pose, sensor, 4.0, settings);
    REQUIRE(expected);
    return expected->range_m;
}

}  // namespace

TEST_CASE("expected range: a wall ahead is at the nearest of the cone's rays, nearer as the robot nears it") {
    const auto map = east_wall();
    const auto expected = expected_range(map, test::estimate_at(1.0, 2.52, 90.0), front_sensor(), 4.0, {});
    REQUIRE(expected);
    // The sensor 0.12 m ahead of the centre; the cone's two middle rays 0.36 degrees off the axis.
    CHECK(expected->range_m == Approx(1.88 / std::cos(15.0 / 21.0 / 2.0 * kDegree)));
    CHECK(expected->per_pose.x() == Approx(-1.0).margin(1e-4));
    CHECK(expected->per_pose.y() == Approx(0.0).margin(1e-12));
    // Beyond the reach the rays are cast to, nothing is there to hear.
    CHECK_FALSE(expected_range(map, test::estimate_at(1.0, 2.52, 90.0), front_sensor(), 1.5, {}));
}

TEST_CASE("expected range: its change with the pose is the range's, to a millimetre's and a hundredth degree's step") {
    const auto map = east_wall();
    // Facing 60 degrees (east-north-east) with the sensor off the centre line: the cone's right
    // edge meets the wall nearest, obliquely, so every derivative is at work.
    const RangeMeasurement sensor{0.0, true, 0.11, 0.06, 30.0, 15.0};
    const Estimate pose = test::estimate_at(1.0, 2.0, 60.0);
    const auto expected = expected_range(map, pose, sensor, 4.0, {});
    REQUIRE(expected);
    const double dx = 1e-3, db = 0.01;
    Estimate moved = pose;
    moved.x += dx;
    CHECK((expected_m(map, moved, sensor) - expected->range_m) / dx == Approx(expected->per_pose.x()).epsilon(1e-3));
    moved = pose;
    moved.y += dx;
    CHECK((expected_m(map, moved, sensor) - expected->range_m) / dx == Approx(expected->per_pose.y()).margin(1e-6));
    moved = pose;
    moved.bearing_deg += db;
    const double per_bearing = (expected_m(map, moved, sensor) - expected->range_m) / (db * kDegree);
    CHECK(per_bearing == Approx(expected->per_pose.z()).epsilon(1e-2));
    CHECK(expected->per_pose.z() != Approx(0.0).margin(0.1));  // turning matters here
}

TEST_CASE("expected range: a wall met at a glancing angle sends nothing back; the wall behind it does") {
    // The robot in a corridor facing east, a wall 0.18 m to its left along the way.
    const auto map = TestWorld(10.0, 5.0).wall(3.0, 0.0, 3.2, 5.0).wall(0.0, 2.7, 10.0, 2.9).grid();
    const Estimate pose = test::estimate_at(1.0, 2.52, 90.0);
    CHECK(expected_m(map, pose, front_sensor()) == Approx(1.88).margin(0.001));
    ExpectedRangeSettings no_limit;
    no_limit.grazing_limit_deg = 90.0;
    CHECK(expected_m(map, pose, front_sensor(), no_limit) < 1.5);  // the side wall, at 7.5 degrees
}

TEST_CASE("fused estimator: a range reading moves the position by the gain, and the covariance shrinks") {
    FusedSettings settings;
    settings.start_position_sd_m = 0.01;
    FusedEstimator filter({1.0, 1.0, 90.0}, settings);
    filter.update_bearing(90.0);
    // The wall ahead is expected at 1.0 m, read at 0.99: the robot is nearer it than believed.
    // P_xx = R = 1e-4, so the gain is a half: x moves 5 mm east, P_xx halves.
    REQUIRE(filter.update_range(1.0, {-1.0, 0.0, 0.0}, 0.99, 0.01, 3.0));
    CHECK(filter.state()[FusedEstimator::px] == Approx(1.005));
    CHECK(filter.state()[FusedEstimator::py] == Approx(1.0));
    CHECK(filter.covariance()(FusedEstimator::px, FusedEstimator::px) == Approx(5e-5));
    CHECK(filter.covariance()(FusedEstimator::py, FusedEstimator::py) == Approx(1e-4));
}

TEST_CASE("fused estimator: a reading beyond the gate is refused and changes nothing") {
    FusedEstimator filter({1.0, 1.0, 90.0}, FusedSettings{});
    filter.update_bearing(90.0);
    const auto before = filter.state();
    const auto covariance = filter.covariance();
    // 0.1 m short, where the filter and the sensor allow sqrt(2e-4) = 0.014 m: something nearer.
    CHECK_FALSE(filter.update_range(1.0, {-1.0, 0.0, 0.0}, 0.9, 0.01, 3.0));
    CHECK(filter.state() == before);
    CHECK(filter.covariance() == covariance);
    // Within three standard deviations it is used.
    CHECK(filter.update_range(1.0, {-1.0, 0.0, 0.0}, 0.96, 0.01, 3.0));
}

TEST_CASE("localise: no echo, the minimum range and a bearing not yet known say nothing; the unexplained is refused") {
    const auto map = east_wall();
    FusedEstimator filter({1.0, 2.52, 90.0}, FusedSettings{});
    const MapLocalisationSettings settings;
    CHECK(localise(filter, map, front_sensor(1.88), settings) == RangeFix::bearing_unknown);
    filter.update_bearing(90.0);
    RangeMeasurement silent = front_sensor(4.0);
    silent.echo = false;
    CHECK(localise(filter, map, silent, settings) == RangeFix::no_echo);
    CHECK(localise(filter, map, front_sensor(0.02), settings) == RangeFix::no_echo);
    CHECK(localise(filter, map, front_sensor(0.5), settings) == RangeFix::refused);  // a box the map lacks
    CHECK(localise(filter, map, front_sensor(1.7), settings) == RangeFix::refused);  // within reach, beyond the gate
    // Further than the wall: nothing in the way does that; the estimate (or the map) is off.
    CHECK(localise(filter, map, front_sensor(2.1), settings) == RangeFix::contradicts);
    CHECK(localise(filter, map, front_sensor(1.88), settings) == RangeFix::used);
    // Facing west 0.88 m from the map's edge, which reflects as a wall does.
    FusedEstimator west({1.0, 2.52, 270.0}, FusedSettings{});
    west.update_bearing(270.0);
    CHECK(localise(west, TestWorld(10.0, 5.0).grid(), front_sensor(0.88), settings) == RangeFix::used);
}

namespace {

constexpr int64_t t0 = 1'000'000;
constexpr int64_t step = 10'000;

// A fused pathfinder on the wall's map, standing at (1.0, 2.52) facing east, believing it stands
// 5 cm further west than it does (its start; the truth is 1.05).
PathfinderSettings standing_believed_west(bool localise = true) {
    PathfinderSettings settings;
    settings.estimator.kind = EstimatorKind::fused;
    settings.estimator.start = {1.0, 2.52, 90.0};
    settings.estimator.fused.start_position_sd_m = 0.05;
    settings.planning.map = std::make_shared<const diddy::map::OccupancyGrid>(east_wall());
    settings.localisation.enabled = localise;
    return settings;
}

diddy::pathfinder::Reading range_reading(int64_t utime, double range_m, const std::string& sensor = "range_front") {
    return {utime, sensor, 0, {{"range", range_m}, {"echo", 1.0}, {"mount_x", 0.12}, {"mount_y", 0.0},
                               {"mount_yaw", 0.0}, {"cone", 15.0}}};
}

void group(Pathfinder& pathfinder, int64_t utime) {
    pathfinder.on_measurement(test::accelerometer(utime, 0.0), utime);
    pathfinder.on_measurement(test::magnetometer(utime, 90.0), utime);
}

// What the front sensor reads from the truth, x = 1.05: 1.83 m to the nearest ray's wall.
const double kTrueRange = 1.83 / std::cos(15.0 / 21.0 / 2.0 * kDegree);

}  // namespace

TEST_CASE("pathfinder: the walls it reads correct an estimate 5 cm off; without localise they do not") {
    Pathfinder localising(standing_believed_west());
    Pathfinder not_localising(standing_believed_west(false));
    for (int i = 0; i < 50; ++i) {
        for (Pathfinder* pathfinder : {&localising, &not_localising}) {
            pathfinder->on_measurement(range_reading(t0 + i * step, kTrueRange), t0 + i * step);
            group(*pathfinder, t0 + i * step);
        }
    }
    CHECK(localising.estimate().x == Approx(1.05).margin(0.005));
    CHECK(localising.range_fixes().used == 50);
    CHECK(not_localising.estimate().x == Approx(1.0).margin(1e-6));
    CHECK(not_localising.range_fixes().used == 0);
    // The reading's sideways position says nothing about y.
    CHECK(localising.estimate().y == Approx(2.52).margin(1e-6));
}

TEST_CASE("pathfinder: a range reading counts after its group, whether it came before or after the group's samples") {
    Pathfinder before(standing_believed_west());
    Pathfinder after(standing_believed_west());
    for (int i = 0; i < 20; ++i) {
        const int64_t utime = t0 + i * step;
        before.on_measurement(range_reading(utime, kTrueRange), utime);
        group(before, utime);
        group(after, utime);
        after.on_measurement(range_reading(utime, kTrueRange), utime);  // its group is processed: a replay
    }
    CHECK(test::same_bits(before.estimate().x, after.estimate().x));
    CHECK(test::same_bits(before.estimate().bearing_deg, after.estimate().bearing_deg));
    CHECK(before.range_fixes().used == 20);
    CHECK(after.range_fixes().used == 20);  // each counted once, however often replayed
}

TEST_CASE("pathfinder: two sensors' readings of one utime count in one order, whichever came first") {
    // Two readings of the front wall that disagree by 1 cm: the second one applied moves the
    // estimate less, so the order shows in the last bits.
    Pathfinder one(standing_believed_west());
    Pathfinder other(standing_believed_west());
    for (int i = 0; i < 10; ++i) {
        const int64_t utime = t0 + i * step;
        one.on_measurement(range_reading(utime, kTrueRange, "range_a"), utime);
        one.on_measurement(range_reading(utime, kTrueRange + 0.01, "range_b"), utime);
        group(one, utime);
        other.on_measurement(range_reading(utime, kTrueRange + 0.01, "range_b"), utime);
        group(other, utime);
        other.on_measurement(range_reading(utime, kTrueRange, "range_a"), utime);  // late, and first of the two
    }
    CHECK(test::same_bits(one.estimate().x, other.estimate().x));
    CHECK(one.range_fixes().used == 20);
    CHECK(other.range_fixes().used == 20);
}

TEST_CASE("pathfinder: readings kept for groups that do not come are dropped after stale_after_ms") {
    Pathfinder pathfinder(standing_believed_west());
    group(pathfinder, t0);
    // The compass and the accelerometer fall silent; the range sensor goes on for a second.
    for (int i = 1; i <= 100; ++i) pathfinder.on_measurement(range_reading(t0 + i * step, kTrueRange), t0 + i * step);
    CHECK(pathfinder.range_fixes().too_late == 49);  // those more than 500 ms before the newest
    group(pathfinder, t0 + 101 * step);
    CHECK(pathfinder.range_fixes().used == 51);
}

TEST_CASE("pathfinder: a reading older than every group it keeps is counted as too late, not used") {
    Pathfinder pathfinder(standing_believed_west());
    for (int i = 0; i < 40; ++i) group(pathfinder, t0 + i * step);  // 390 ms of groups; it keeps 250 ms
    const double x = pathfinder.estimate().x;
    pathfinder.on_measurement(range_reading(t0, kTrueRange), t0 + 39 * step);
    CHECK(pathfinder.range_fixes().too_late == 1);
    CHECK(pathfinder.estimate().x == x);
}

TEST_CASE("pathfinder: dead reckoning takes no range reading for its estimate") {
    PathfinderSettings settings = standing_believed_west();
    settings.estimator.kind = EstimatorKind::dead_reckoning;
    Pathfinder pathfinder(settings);
    for (int i = 0; i < 10; ++i) {
        pathfinder.on_measurement(range_reading(t0 + i * step, kTrueRange), t0 + i * step);
        group(pathfinder, t0 + i * step);
    }
    CHECK(pathfinder.estimate().x == 1.0);
    CHECK(pathfinder.range_fixes().used == 0);
}
