// maps/warehouse.lanes.toml (scripts/make-maps.py writes it): what docs/traffic.md says of it.
#include "lane_file.hpp"
#include "lane_routes.hpp"

#include <catch2/catch.hpp>

using namespace diddy::traffic;

TEST_CASE("the warehouse's lanes are a graph a fleet can drive, off every wall", "[lanes]") {
    const LoadedLanes lanes = load_lanes(MAPS_DIR "/warehouse.lanes.toml");  // throws if not
    const LaneGraph& graph = lanes.graph;
    REQUIRE(not_strongly_connected(graph).empty());
    for (const char* place : {"bay-1", "bay-6", "dock-1", "dock-2", "shelf-1-low", "shelf-8-high"}) {
        INFO(place);
        REQUIRE(graph.find(place));
        REQUIRE_FALSE(graph.node(*graph.find(place)).box);
    }
    // docs/traffic.md quotes this bound.
    REQUIRE(lanes.deadlock_free_up_to == 15);
}

TEST_CASE("the warehouse's aisles are one-way, alternately north and south", "[lanes]") {
    const LaneGraph graph = load_lanes(MAPS_DIR "/warehouse.lanes.toml").graph;
    const auto up = shortest_route(graph, *graph.find("shelf-1-low"), *graph.find("shelf-1-high"));
    REQUIRE(up);
    REQUIRE(up->length_m == Approx(4.0));  // straight up aisle 1
    const auto down = shortest_route(graph, *graph.find("shelf-1-high"), *graph.find("shelf-1-low"));
    REQUIRE(down);
    REQUIRE(down->length_m > 8.0);  // round by another aisle: aisle 1 runs north only
}
