// The arrival line diddy-bench's sim_batch reads a batch run's figures from
// (bench/diddy-bench/route_arrival_line.hpp): the line diddy-ctl goto --wait prints.
#include "route_arrival_line.hpp"

#include "bench_setup.hpp"

#include <catch2/catch.hpp>

using namespace diddy::bench;

TEST_CASE("the arrival line gives the route's robot time and wall time", "[bench][route_arrival]") {
    const RouteArrival arrival =
        parse_route_arrival("arrived at destination (2.500000, 3.500000) in 49.64 s of robot time (0.19 s wall)\n");
    REQUIRE(arrival.robot_s == Approx(49.64));
    REQUIRE(arrival.wall_s == Approx(0.19));
}

TEST_CASE("the arrival line is found among a host's log lines", "[bench][route_arrival]") {
    const std::string log =
        "07:10:01.123 info  [bench_batch/host] batch run: messages stay in this host\n"
        "07:10:01.200 info  [bench_batch/pathfinder] route to (2.5, 3.5) arrived at destination\n"
        "arrived at destination (2.500000, 3.500000) in 49.64 s of robot time (12.05 s wall)\n"
        "  estimate: (2.49, 3.51)\n"
        "arrived at destination (9.000000, 9.000000) in 1.00 s of robot time (1.00 s wall)\n";
    const RouteArrival arrival = parse_route_arrival(log);
    REQUIRE(arrival.robot_s == Approx(49.64));
    REQUIRE(arrival.wall_s == Approx(12.05));
}

TEST_CASE("output without an arrival line is refused: the route did not arrive", "[bench][route_arrival]") {
    REQUIRE_THROWS_WITH(parse_route_arrival("diddy-ctl: the route did not arrive within 120 s\n  estimate: (1, 1)\n"),
                        Catch::Contains("no arrival line") && Catch::Contains("the route did not arrive"));
    REQUIRE_THROWS_AS(parse_route_arrival(""), BenchError);
}

TEST_CASE("a malformed arrival line is refused, quoted, with the shape it should have", "[bench][route_arrival]") {
    for (const std::string line : {"arrived at destination (2.5, 3.5) in 49.64 s of robot time",
                                   "arrived at destination (2.5, 3.5) in s of robot time (0.19 s wall)",
                                   "arrived at destination (2.5, 3.5) in 49.64 s of robot time (fast s wall)",
                                   "arrived at destination (2.5, 3.5) in 49.64 s of robot time (0.19 s wall) and more"}) {
        CAPTURE(line);
        REQUIRE_THROWS_WITH(parse_route_arrival(line + "\n"),
                            Catch::Contains("the arrival line \"" + line + "\" is not") &&
                                Catch::Contains("in S s of robot time (W s wall)"));
    }
}
