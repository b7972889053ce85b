// Lane graphs built from drawings: nodes about spacing_m apart, shared points joined, and every
// drawing a fleet could not drive refused with the lane, the point and the fix.
#include "lane_drawings.hpp"
#include "lane_error.hpp"
#include "lane_file.hpp"
#include "lane_graph.hpp"
#include "lane_routes.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

using namespace diddy::traffic;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

TEST_CASE("a lane is cut into nodes at least spacing_m apart, as near it as fits", "[lanes]") {
    const LaneGraph graph = build_lane_graph(testing::square_ring());
    REQUIRE(graph.size() == 16);  // each 2 m side in 4 parts of 0.5 m; the corners shared
    for (const LaneNode& node : graph.nodes()) {
        REQUIRE(node.next.size() == 1);
        REQUIRE(node.previous.size() == 1);
        REQUIRE(graph.distance(static_cast<int>(&node - graph.nodes().data()), node.next[0]) == Approx(0.5));
        REQUIRE_FALSE(node.box);
        REQUIRE(node.conflicts.empty());
    }
    REQUIRE(graph.find("south-0"));
    REQUIRE(graph.find("east-2"));
    REQUIRE(not_strongly_connected(graph).empty());
    REQUIRE(fewest_stops_on_a_cycle(graph) == 16);
}

TEST_CASE("routes follow the lanes' direction only", "[lanes]") {
    const LaneGraph graph = build_lane_graph(testing::square_ring());
    const int a = *graph.find("south-1");  // (1.5, 1)
    const int b = *graph.find("south-0");  // (1, 1), just behind it
    const auto route = shortest_route(graph, a, b);
    REQUIRE(route);
    REQUIRE(route->length_m == Approx(7.5));  // the long way round, never backwards
    REQUIRE(route->nodes.front() == a);
    REQUIRE(route->nodes.back() == b);
    const auto closed = shortest_route(graph, a, b, [&](int node) { return node == *graph.find("north-2"); });
    REQUIRE_FALSE(closed);
}

TEST_CASE("forks, merges and crossings are boxes, where no robot stops", "[lanes]") {
    LaneDrawing drawing = testing::square_ring();
    drawing.lanes.push_back({"middle", {{2.0, 1.0}, {2.0, 3.0}}});  // a shortcut north, crossing nothing
    const LaneGraph graph = build_lane_graph(drawing);
    const int fork = *graph.find("south-2");
    REQUIRE(graph.node(fork).next.size() == 2);
    REQUIRE(graph.node(fork).box);
    REQUIRE(graph.node(*graph.find("south-1")).box == false);
    REQUIRE(fewest_stops_on_a_cycle(graph) < 16);
}

TEST_CASE("a drawing a fleet cannot drive is refused with the fix", "[lanes]") {
    SECTION("two lanes crossing between their points") {
        LaneDrawing drawing = testing::square_ring();
        drawing.lanes.push_back({"diagonal", {{1.2, 1.3}, {2.8, 2.9}}});
        drawing.lanes.push_back({"back", {{2.8, 2.9}, {1.3, 2.9}, {1.2, 1.3}}});
        drawing.lanes.push_back({"cut", {{1.0, 2.0}, {3.0, 2.0}}});
        REQUIRE_THROWS_WITH(build_lane_graph(drawing), Contains("without a node there") && Contains("add ["));
    }
    SECTION("a lane that runs both ways") {
        LaneDrawing drawing = testing::square_ring();
        drawing.lanes.push_back({"wrong-way", {{3.0, 1.0}, {1.0, 1.0}}});
        REQUIRE_THROWS_WITH(build_lane_graph(drawing), Contains("a lane is one-way"));
    }
    SECTION("a place off every lane") {
        LaneDrawing drawing = testing::square_ring();
        drawing.places.push_back({"s1", "station", 1.6, 1.0});
        REQUIRE_THROWS_WITH(build_lane_graph(drawing), Contains("s1") && Contains("the nearest is south-1"));
    }
    SECTION("a place at a fork") {
        LaneDrawing drawing = testing::square_ring();
        drawing.lanes.push_back({"middle", {{2.0, 1.0}, {2.0, 3.0}}});
        drawing.places.push_back({"s1", "station", 2.0, 1.0});
        REQUIRE_THROWS_WITH(build_lane_graph(drawing), Contains("no robot may stop there"));
    }
    SECTION("a place of an unknown kind") {
        LaneDrawing drawing = testing::square_ring();
        drawing.places.push_back({"s1", "dock", 1.0, 1.0});
        REQUIRE_THROWS_WITH(build_lane_graph(drawing), Contains("use \"station\", \"parking\" or \"charger\""));
    }
}

TEST_CASE("a lanes file is read, and a graph with a dead end refused", "[lanes]") {
    const auto file = testing::write_file("dead.lanes.toml", R"(spacing_m = 0.5
[[lanes]]
name = "a"
points = [[1.0, 1.0], [3.0, 1.0]]
)");
    REQUIRE_THROWS_WITH(load_lanes(file), Contains("leads nowhere") && Contains("join its lane"));
}

TEST_CASE("a lanes file that does not exist is refused with its path, where it was looked for, and the fix",
          "[lanes]") {
    const auto absolute = testing::write_file("here.lanes.toml", "").parent_path() / "no-such.lanes.toml";
    REQUIRE_THROWS_WITH(read_lane_drawing(absolute), StartsWith(absolute.string() + ": no such file; ") &&
                                                         Contains("give the lane drawing's path") &&
                                                         Contains("maps/warehouse.lanes.toml"));
    const std::filesystem::path relative = "no-such-folder/no-such.lanes.toml";
    REQUIRE_THROWS_WITH(read_lane_drawing(relative),
                        StartsWith(relative.string() + ": no such file in the working directory " +
                                   std::filesystem::current_path().string() + "; ") &&
                            Contains("relative to the working directory or absolute"));
    REQUIRE_THROWS_WITH(load_lanes(relative), StartsWith(relative.string() + ": no such file"));
}

TEST_CASE("a lanes file's mistakes name the key", "[lanes]") {
    REQUIRE_THROWS_WITH(load_lanes(testing::write_file("a.toml", "spacing = 0.5\n[[lanes]]\nname = \"a\"\npoints = []\n")),
                        Contains("unknown key \"spacing\"") && Contains("spacing_m"));
    REQUIRE_THROWS_WITH(load_lanes(testing::write_file("b.toml", "[[lanes]]\nname = \"a\"\npoints = [[1.0]]\n")),
                        Contains("lane a point 1 must be a point [x, y]"));
    REQUIRE_THROWS_WITH(load_lanes(testing::write_file("c.toml", "map = \"none.yaml\"\n")), Contains("no [[lanes]]"));
    REQUIRE_THROWS_WITH(load_lanes(testing::write_file("d.toml", "spacing_m = \"0.5\"\n")),
                        Contains("spacing_m must be a number of metres"));
    REQUIRE_THROWS_WITH(load_lanes(testing::write_file("e.toml", "map = 3\n")), Contains("map must be a file name"));
}
