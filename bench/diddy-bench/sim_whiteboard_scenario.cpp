#include "sim_whiteboard_scenario.hpp"

namespace diddy::bench {

WhiteboardLoopLatency measure_whiteboard_loop_latency(const BenchPaths& paths, const BenchOptions& options, int port) {
    WhiteboardLoopLatency result;
    result.direct = measure_loop_latency(paths, options, port, "sim_whiteboard/direct", {.whiteboard = false});
    result.whiteboard = measure_loop_latency(paths, options, port + 1, "sim_whiteboard/whiteboard", {.whiteboard = true});
    return result;
}

}  // namespace diddy::bench
