#pragma once
// The line that says a route arrived, as diddy-ctl goto --wait prints it and a batch run's
// host (diddy-host --batch, the same code) on its stdout:
//
//   arrived at destination (2.500000, 3.500000) in 49.64 s of robot time (0.067 s wall)
//
// Its two figures are the route's own: robot time from the first physical state after the
// GOTO to the arrival, and the wall time over the same span (the host's clock, printed to
// 1 ms).

#include <string>

namespace diddy::bench {

struct RouteArrival {
    double robot_s = 0;
    double wall_s = 0;
};

// The arrival line among the lines of `output` (a log may hold other lines: the first that
// begins "arrived at " is it). Throws BenchError when there is none, or when that line has
// not the shape above, quoting it.
RouteArrival parse_route_arrival(const std::string& output);

}  // namespace diddy::bench
