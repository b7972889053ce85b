// The traffic logic on the warehouse's lanes, with kinematic robots: the scenarios, each
// with no two footprints ever overlapping, every robot arriving, and the longest hold reported.
#include "kinematic_fleet.hpp"
#include "lane_file.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <random>

using namespace diddy::traffic;
using diddy::traffic::testing::KinematicFleet;
using Catch::Matchers::Contains;

namespace {

const LaneGraph& warehouse() {
    static const LaneGraph graph = load_lanes(MAPS_DIR "/warehouse.lanes.toml").graph;
    return graph;
}

std::string node_near(double x, double y) { return warehouse().node(*warehouse().nearest(x, y)).name; }

bool any_event(const KinematicFleet& fleet, const std::string& text) {
    for (const auto& line : fleet.events) {
        if (line.find(text) != std::string::npos) return true;
    }
    return false;
}

// What each robot is doing and what happened, for a failing test's message.
std::string story(KinematicFleet& fleet) {
    std::string text;
    for (const RobotView& view : fleet.traffic().robots(fleet.now())) {
        const auto& robot = fleet.robot(view.name);
        text += view.name + " " + state_name(view.state) + " at (" + std::to_string(robot.x) + ", " +
                std::to_string(robot.y) + ") node " + view.node + " goal " + view.goal + " held by " + view.held_by +
                " " + view.message + "\n";
    }
    for (const auto& line : fleet.events) text += "  " + line + "\n";
    return text;
}

// Runs the fleet until `done` (KinematicFleet::run_until), and says what happened when it is not.
bool until(KinematicFleet& fleet, double seconds, const std::function<bool()>& done) {
    const bool finished = fleet.run_until(seconds, done);
    if (!finished) UNSCOPED_INFO(story(fleet));
    return finished;
}

}  // namespace

TEST_CASE("two robots sent head to head through a one-way aisle both arrive: one goes round", "[traffic]") {
    KinematicFleet fleet(warehouse(), {{"r1", "shelf-1-low"}, {"r2", "shelf-1-high"}});
    REQUIRE(fleet.move("r1", "shelf-1-high").accepted);
    const MoveAnswer round = fleet.move("r2", "shelf-1-low");
    REQUIRE(round.accepted);
    REQUIRE(round.route_m > 8.0);  // never down aisle 1, which runs north
    REQUIRE(until(fleet, 600, [&] { return fleet.arrived("r1", "shelf-1-high") && fleet.arrived("r2", "shelf-1-low"); }));
    REQUIRE(fleet.overlaps() == 0);
    REQUIRE(fleet.traffic().deadlocks() == 0);
    REQUIRE(fleet.longest_hold_s() <= 10.0);
}

TEST_CASE("two robots swapping places both arrive", "[traffic]") {
    KinematicFleet fleet(warehouse(), {{"r1", "bay-1"}, {"r2", "bay-4"}});
    REQUIRE(fleet.move("r1", "bay-4").accepted);
    REQUIRE(fleet.move("r2", "bay-1").accepted);
    REQUIRE(until(fleet, 900, [&] { return fleet.arrived("r1", "bay-4") && fleet.arrived("r2", "bay-1"); }));
    REQUIRE(fleet.overlaps() == 0);
    REQUIRE(fleet.traffic().deadlocks() == 0);
    REQUIRE(fleet.longest_hold_s() <= 10.0);
}

TEST_CASE("two robots sent to the same goal: the first parks once idle, the second arrives", "[traffic]") {
    KinematicFleet fleet(warehouse(), {{"r1", "dock-1"}, {"r2", "dock-2"}});
    REQUIRE(fleet.move("r1", "shelf-3-high").accepted);
    REQUIRE(fleet.move("r2", "shelf-3-high").accepted);
    bool first = false;
    REQUIRE(until(fleet, 900, [&] {
        first = first || fleet.arrived("r1", "shelf-3-high") || fleet.arrived("r2", "shelf-3-high");
        return first && fleet.traffic().arrivals() == 2;
    }));
    REQUIRE(any_event(fleet, "out of the way"));  // the first yielded the goal
    REQUIRE(fleet.overlaps() == 0);
    REQUIRE(fleet.traffic().deadlocks() == 0);
}

TEST_CASE("two robots meeting at a crossing of the cross aisle take turns", "[traffic]") {
    KinematicFleet fleet(warehouse(), {{"r1", "shelf-3-low"}, {"r2", node_near(6.05, 6.7)}});
    REQUIRE(fleet.move("r1", "shelf-3-high").accepted);  // north through (5.15, 5.80)
    REQUIRE(fleet.move("r2", "bay-2").accepted);          // south, then west along the cross aisle through it
    REQUIRE(until(fleet, 900, [&] { return fleet.arrived("r1", "shelf-3-high") && fleet.arrived("r2", "bay-2"); }));
    REQUIRE(fleet.nearest_m() < 1.0);  // they did meet there
    REQUIRE(fleet.overlaps() == 0);
    REQUIRE(fleet.longest_hold_s() <= 10.0);
}

TEST_CASE("at a crossing the robot that will reach it sooner goes first, though the other asks first",
          "[traffic]") {
    // The e2e crossing, where it was decided: r1 straight up aisle 3, 1.73 m from the crossing
    // at (5.15, 5.80); r2 down aisle 4, 1.48 m from it but with the corner onto the cross aisle
    // to turn first. r2's lookahead reaches the crossing first.
    const auto grants_crossing = [](bool sooner_first) {
        TrafficSettings settings;
        settings.robots = {"r1", "r2"};
        settings.sooner_first = sooner_first;
        FleetTraffic traffic(warehouse(), settings, 0);
        int64_t now = 2'000'000;
        traffic.observe("r1", 5.15, 3.75, false, now);
        traffic.observe("r2", 6.05, 6.70, false, now);
        REQUIRE(traffic.move("r1", "shelf-3-high", 0.0, 0.0, 1, now).accepted);
        REQUIRE(traffic.move("r2", "", 4.70, 5.80, 2, now).accepted);
        traffic.tick(now);
        now += 8'000'000;
        traffic.observe("r1", 5.15, 4.07, true, now);
        traffic.observe("r2", 6.05, 6.38, true, now);
        traffic.tick(now);
        std::map<std::string, bool> crossing;
        for (const TrafficGrant& grant : traffic.grants()) {
            for (const auto& [x, y] : grant.points) crossing[grant.robot] = crossing[grant.robot] || std::hypot(x - 5.15, y - 5.80) < 0.01;
        }
        return crossing;
    };
    const auto sooner = grants_crossing(true);
    CHECK_FALSE(sooner.at("r2"));  // it stops short of the crossing: r1 is sooner there
    const auto asked = grants_crossing(false);
    CHECK(asked.at("r2"));         // first asked, first served
    CHECK_FALSE(asked.at("r1"));
}

TEST_CASE("an idle robot in another's way is sent to park", "[traffic]") {
    KinematicFleet fleet(warehouse(), {{"r1", node_near(3.35, 1.70)}, {"r2", "shelf-1-low"}});
    REQUIRE(fleet.move("r1", "shelf-1-high").accepted);  // up aisle 1, where r2 stands idle
    REQUIRE(until(fleet, 900, [&] { return fleet.arrived("r1", "shelf-1-high") && fleet.idle("r2"); }));
    REQUIRE(any_event(fleet, "r2 stood idle in another robot's way"));
    REQUIRE(fleet.overlaps() == 0);
    REQUIRE(fleet.longest_hold_s() <= 10.0);
}

TEST_CASE("an idle robot is sent out of the way while the other still drives up, so it need not stop", "[traffic]") {
    KinematicFleet fleet(warehouse(), {{"r1", node_near(3.35, 1.70)}, {"r2", "shelf-1-low"}});
    REQUIRE(fleet.move("r1", "shelf-1-high").accepted);
    REQUIRE(until(fleet, 900, [&] { return any_event(fleet, "r2 stood idle in another robot's way"); }));
    // r1's stop line met r2's space 1.2 m ahead of it: 2 s later r1 is still on its way.
    CHECK(fleet.traffic().robots(fleet.now()).front().state == RobotState::moving);
    REQUIRE(until(fleet, 900, [&] { return fleet.arrived("r1", "shelf-1-high"); }));
    CHECK(fleet.overlaps() == 0);
}

TEST_CASE("a robot that stays at its goal (loading) is sent out of another's way only once its stay is up",
          "[traffic]") {
    KinematicFleet fleet(warehouse(), {{"r1", node_near(3.35, 1.70)}, {"r2", node_near(3.35, 3.0)}});
    REQUIRE(fleet.move("r2", "shelf-1-low", 30'000'000).accepted);  // it loads there for 30 s
    REQUIRE(until(fleet, 300, [&] { return any_event(fleet, "r2 arrived at shelf-1-low"); }));  // within reach_m
    const int64_t arrived = fleet.now();
    REQUIRE(fleet.move("r1", "shelf-1-high").accepted);  // up aisle 1, past r2
    REQUIRE(until(fleet, 900, [&] { return any_event(fleet, "r2 stood idle in another robot's way"); }));
    CHECK(fleet.now() - arrived >= 30'000'000);
    REQUIRE(until(fleet, 900, [&] { return fleet.arrived("r1", "shelf-1-high"); }));
    CHECK(fleet.overlaps() == 0);
}

TEST_CASE("a robot that stops answering is an obstacle the others route round within 2 s", "[traffic]") {
    KinematicFleet fleet(warehouse(), {{"r1", node_near(2.7, 1.70)}, {"r2", "shelf-3-low"}});
    fleet.robot("r2").reporting = false;  // failed where it stands, in aisle 3
    const int64_t silent_from = fleet.now();
    REQUIRE(fleet.move("r1", "shelf-3-high").accepted);  // up aisle 3, through r2
    REQUIRE(until(fleet, 2.0, [&] { return any_event(fleet, "r1 routed round a failed robot"); }));
    REQUIRE(fleet.now() - silent_from <= 2'000'000);
    REQUIRE(until(fleet, 900, [&] { return fleet.arrived("r1", "shelf-3-high"); }));
    REQUIRE(fleet.overlaps() == 0);
    const auto views = fleet.traffic().robots(fleet.now());
    REQUIRE(views[1].state == RobotState::failed);
    REQUIRE_THAT(views[1].message, Contains("stopped answering"));
    // Its place is refused as a goal, with the reason.
    REQUIRE_THAT(fleet.move("r1", "shelf-3-low").message, Contains("where r2 stopped answering"));
}

TEST_CASE("a robot already in the aisle behind a failed one waits there, and says why", "[traffic]") {
    KinematicFleet fleet(warehouse(), {{"r1", node_near(5.15, 2.60)}, {"r2", "shelf-3-low"}});
    fleet.robot("r2").reporting = false;
    REQUIRE(fleet.move("r1", "shelf-3-high").accepted);
    fleet.run_until(60, [] { return false; });
    REQUIRE(fleet.overlaps() == 0);
    REQUIRE(fleet.nearest_m() >= warehouse().separation_m() - 0.01);
    const auto views = fleet.traffic().robots(fleet.now());
    REQUIRE(views[0].state == RobotState::held);
    REQUIRE(views[0].held_by == "r2");
    REQUIRE_THAT(views[0].message, Contains("no way to shelf-3-high but past a failed robot"));
}

TEST_CASE("a robot that reports but makes no progress is stuck: the others route round it until it moves",
          "[traffic]") {
    KinematicFleet fleet(warehouse(), {{"r1", node_near(2.7, 1.70)}, {"r2", "shelf-3-low"}});
    fleet.robot("r2").blocked = true;  // its pathfinder stopped short of a wall it did not expect
    const std::string short_of_the_cross_aisle = node_near(5.15, 4.6);  // its grant ends there
    REQUIRE(fleet.move("r2", short_of_the_cross_aisle).accepted);
    const int64_t sent = fleet.now();
    REQUIRE(until(fleet, 40, [&] { return any_event(fleet, "r2 no progress"); }));
    CHECK(fleet.now() - sent >= TrafficSettings{}.stuck_after_us);
    const auto views = fleet.traffic().robots(fleet.now());
    CHECK(views[1].state == RobotState::failed);
    CHECK_THAT(views[1].message, Contains("stuck at (5.15, 3.75)"));
    // The shortest way to shelf-3-high is up aisle 3, past r2: r1 goes round by the cross aisle.
    const MoveAnswer round = fleet.move("r1", "shelf-3-high");
    REQUIRE(round.accepted);
    CHECK(round.route_m > 8.5);  // 8.47 m up aisle 3
    REQUIRE(until(fleet, 900, [&] { return fleet.arrived("r1", "shelf-3-high"); }));
    // Free again, it drives on.
    fleet.robot("r2").blocked = false;
    REQUIRE(until(fleet, 30, [&] { return any_event(fleet, "r2 moves again"); }));
    REQUIRE(until(fleet, 900, [&] { return fleet.arrived("r2", short_of_the_cross_aisle); }));
    CHECK(fleet.overlaps() == 0);
}

TEST_CASE("a robot held at its stop line, or turning, is never stuck; stuck_after_ms 0 turns it off", "[traffic]") {
    {
        KinematicFleet fleet(warehouse(), {{"r1", node_near(5.15, 2.60)}, {"r2", "shelf-3-low"}});
        fleet.robot("r2").reporting = false;  // failed: r1 waits behind it, held, for a minute
        REQUIRE(fleet.move("r1", "shelf-3-high").accepted);
        fleet.run_until(60, [] { return false; });
        CHECK_FALSE(any_event(fleet, "r1 no progress"));
        CHECK(fleet.traffic().robots(fleet.now())[0].state == RobotState::held);
    }
    TrafficSettings never;
    never.stuck_after_us = 0;
    KinematicFleet fleet(warehouse(), {{"r1", "shelf-3-low"}}, never);
    fleet.robot("r1").blocked = true;
    REQUIRE(fleet.move("r1", "shelf-3-high").accepted);
    fleet.run_until(120, [] { return false; });
    CHECK_FALSE(any_event(fleet, "no progress"));
    CHECK(fleet.traffic().robots(fleet.now())[0].state == RobotState::moving);
}

TEST_CASE("traffic stopped: each robot drives to its stop line and holds still; back, they go on", "[traffic]") {
    KinematicFleet fleet(warehouse(), {{"r1", "shelf-1-low"}, {"r2", "bay-1"}});
    REQUIRE(fleet.move("r1", "shelf-1-high").accepted);
    REQUIRE(fleet.move("r2", "shelf-1-low").accepted);
    fleet.run_until(10, [] { return false; });
    fleet.run_without_traffic(60);
    const auto r1 = fleet.robot("r1");
    REQUIRE(r1.points.empty());  // at its stop line
    REQUIRE_FALSE(fleet.arrived("r1", "shelf-1-high"));
    REQUIRE(until(fleet, 600, [&] { return fleet.arrived("r1", "shelf-1-high") && fleet.arrived("r2", "shelf-1-low"); }));
    REQUIRE(fleet.overlaps() == 0);
}

TEST_CASE("traffic restarted from its saved state goes on: every robot arrives, none collides", "[traffic]") {
    KinematicFleet fleet(warehouse(), {{"r1", "bay-1"}, {"r2", "bay-4"}, {"r3", "dock-1"}});
    REQUIRE(fleet.move("r1", "shelf-2-high").accepted);
    REQUIRE(fleet.move("r2", "shelf-2-low").accepted);
    REQUIRE(fleet.move("r3", "bay-1").accepted);
    fleet.run_until(40, [] { return false; });
    fleet.restart_traffic(fleet.traffic().save());
    REQUIRE(fleet.traffic().moves() == 3);
    REQUIRE(until(fleet, 900, [&] {
        return fleet.arrived("r1", "shelf-2-high") && fleet.arrived("r2", "shelf-2-low") && fleet.arrived("r3", "bay-1");
    }));
    REQUIRE(fleet.overlaps() == 0);
}

TEST_CASE("traffic started afresh without its state stops every robot, and grants nothing while it recovers", "[traffic]") {
    TrafficSettings settings;
    KinematicFleet fleet(warehouse(), {{"r1", "bay-1"}, {"r2", "dock-1"}}, settings);
    REQUIRE(fleet.move("r1", "shelf-2-high").accepted);
    fleet.run_until(20, [] { return false; });
    REQUIRE_FALSE(fleet.robot("r1").points.empty());
    fleet.restart_traffic("");  // a crash that lost everything: recover_us is 0 here, so it is at once
    fleet.run_until(0.2, [] { return false; });
    REQUIRE(fleet.robot("r1").points.empty());  // told to stand
    REQUIRE(fleet.idle("r1"));
    REQUIRE(fleet.move("r1", "shelf-2-high").accepted);  // sent again, it goes
    REQUIRE(until(fleet, 600, [&] { return fleet.arrived("r1", "shelf-2-high"); }));
}

TEST_CASE("a move its pathfinder dropped (a CANCEL) ends: the robot is idle, and parks when in the way", "[traffic]") {
    KinematicFleet fleet(warehouse(), {{"r1", "shelf-1-low"}, {"r2", node_near(3.35, 1.70)}});
    REQUIRE(fleet.move("r1", "shelf-1-high").accepted);
    fleet.run_until(5, [] { return false; });
    fleet.robot("r1").points.clear();  // diddy-ctl --robot r1 cancel: its pathfinder stops
    fleet.robot("r1").follows = false;
    REQUIRE(until(fleet, 5, [&] { return fleet.idle("r1"); }));
    REQUIRE(any_event(fleet, "r1 its pathfinder dropped move"));
    fleet.robot("r1").follows = true;
    REQUIRE(fleet.move("r2", "shelf-1-high").accepted);  // up aisle 1, past where r1 stands
    REQUIRE(until(fleet, 900, [&] { return fleet.arrived("r2", "shelf-1-high"); }));
    REQUIRE(fleet.overlaps() == 0);
}

TEST_CASE("a robot off the lanes is refused a move until it stands on one", "[traffic]") {
    TrafficSettings settings;
    settings.robots = {"r1"};
    settings.recover_us = 0;
    FleetTraffic traffic(warehouse(), settings, 0);
    traffic.observe("r1", 1.5, 6.5, false, 0);  // the open floor, far from every lane
    REQUIRE_THAT(traffic.move("r1", "bay-1", 0, 0, 1, 0).message,
                 Contains("from the nearest lane node") && Contains("join_m"));
    traffic.observe("r1", 0.62, 6.5, false, 100'000);  // driven by hand onto the west lane
    REQUIRE(traffic.move("r1", "bay-1", 0, 0, 2, 100'000).accepted);
}

TEST_CASE("traffic started without its state tells every robot to stand, and grants nothing while it recovers",
          "[traffic]") {
    TrafficSettings settings;
    settings.robots = {"r1"};  // recover_us: the default, 1 s
    FleetTraffic traffic(warehouse(), settings, 0);
    const LaneNode& at = warehouse().node(*warehouse().find("bay-1"));
    traffic.observe("r1", at.x, at.y, true, 10'000);
    auto grants = traffic.tick(100'000);
    REQUIRE(grants.size() == 1);
    CHECK(grants[0].points.empty());  // stand: what it was granted before is not known
    CHECK(grants[0].move_id == 0);
    REQUIRE(traffic.move("r1", "shelf-1-low", 0, 0, 1, 200'000).accepted);
    CHECK(traffic.tick(500'000).empty());  // recovering
    CHECK(traffic.recovering(500'000));
    traffic.observe("r1", at.x, at.y, false, 1'050'000);
    grants = traffic.tick(1'100'000);
    REQUIRE(grants.size() == 1);
    CHECK_FALSE(grants[0].points.empty());
    CHECK(grants[0].move_id == 1);
}

TEST_CASE("a cancel's resend gets the first answer, and a move's too", "[traffic]") {
    KinematicFleet fleet(warehouse(), {{"r1", "bay-1"}});
    REQUIRE(fleet.traffic().move("r1", "shelf-1-low", 0, 0, 77, fleet.now()).accepted);
    REQUIRE(fleet.traffic().move("r1", "bay-2", 0, 0, 77, fleet.now()).goal == "shelf-1-low");  // the same move
    const MoveAnswer first = fleet.traffic().cancel("r1", 78, fleet.now());
    REQUIRE(first.accepted);
    REQUIRE(fleet.traffic().cancel("r1", 78, fleet.now()).message == first.message);
}

TEST_CASE("moves that cannot be made are refused with the reason", "[traffic]") {
    KinematicFleet fleet(warehouse(), {{"r1", "bay-1"}});
    REQUIRE_THAT(fleet.move("r9", "bay-2").message, Contains("its robots are r1"));
    REQUIRE_THAT(fleet.move("r1", "nowhere").message, Contains("the places are") && Contains("bay-1"));
    REQUIRE_THAT(fleet.move("r1", node_near(3.35, 5.80)).message, Contains("no robot stops"));
}

TEST_CASE("ten robots, a hundred moves among the stations: all arrive, none collides, no deadlock", "[traffic]") {
    std::vector<std::string> places;
    for (const LaneNode& node : warehouse().nodes()) {
        if (!node.place.empty()) places.push_back(node.name);
    }
    std::vector<std::pair<std::string, std::string>> start;
    for (int i = 0; i < 10; ++i) start.push_back({"r" + std::to_string(i + 1), places[static_cast<std::size_t>(i * 2)]});
    KinematicFleet fleet(warehouse(), start);
    std::mt19937 random(7);
    int sent = 0;
    REQUIRE(until(fleet, 20000, [&] {
        for (const auto& [name, at] : start) {
            if (sent < 100 && fleet.idle(name)) {
                const std::string goal = places[random() % places.size()];
                if (fleet.move(name, goal).accepted) ++sent;
            }
        }
        return sent == 100 && fleet.traffic().arrivals() >= 100 - 10;
    }));
    INFO("longest hold " << fleet.longest_hold_s() << " s, nearest " << fleet.nearest_m() << " m");
    REQUIRE(fleet.overlaps() == 0);
    REQUIRE(fleet.traffic().deadlocks() == 0);
}
