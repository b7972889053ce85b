#pragma once
// A batch run (diddy-host --batch LOG): a headless experiment whose host keeps its messages in
// the host, writes them to an LCM event log, takes its command from the config's [batch]
// table and exits when the route is over. What the config must say for that, and what it must
// not ask for: everything that needs the wire (docs/simulation.md, "A batch run").

#include "load_spec.hpp"

#include <chrono>
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace diddy::host {

struct BatchConfig {
    struct Point {
        double x = 0.0;
        double y = 0.0;
    };
    // [batch] goto = [X, Y] (one destination) or route = [[X, Y], ...] (waypoints in order,
    // the last the destination): sent as diddy-ctl goto and goto --append send them, the last
    // waited for as goto --wait waits.
    std::vector<Point> route;
    std::chrono::milliseconds within{std::chrono::seconds(120)};  // [batch] within_s: wall time for the route
    // [batch] within_robot_s: robot time for the route, counted from its first state; none by
    // default. A robot that never arrives ends the run at the same step every time.
    std::optional<std::chrono::microseconds> within_robot;
};

// Reads the [batch] table; throws ConfigError naming the file, the key and the fix (no
// table, neither goto nor route or both, a bad one, an unknown key).
BatchConfig read_batch_config(const std::filesystem::path& file);

// Why this host cannot run as a batch run ("" when it can): a pathfinder that reads its
// measurements through the whiteboard (source = "whiteboard", its default) needs
// diddy-dbwriter on the wire; an isolated instance runs in a child host on the wire; a host
// with in_host_delivery = false asks for the wire itself.
std::string batch_refusal(const std::optional<std::filesystem::path>& file, const std::vector<LoadSpec>& loads,
                          const std::set<std::string>& isolate, bool in_host_delivery);

}  // namespace diddy::host
