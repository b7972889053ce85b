#pragma once
// The route as the panel has seen it commanded and answered: the pathfinder publishes only
// the waypoint it heads for, so the queued ones are followed here from DIDDY_COMMAND (anyone's:
// the panel's own, diddy-ctl's, an adaptation's) and DIDDY_COMMAND_REPLY (only accepted
// commands change it), and the ones reached are dropped as the estimate's destination moves on.

#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <vector>

namespace diddy::panel {

struct Point {
    double x = 0.0;
    double y = 0.0;
    bool operator==(const Point& other) const { return x == other.x && y == other.y; }
};

class RouteMirror {
public:
    // A command on DIDDY_COMMAND: kept until its answer (the newest 64 unanswered ones).
    void on_command(int64_t request_id, int8_t action, Point point);
    // The first answer to it: an accepted one changes the route. `now_ms` is the wall clock.
    void on_reply(int64_t request_id, bool accepted, int64_t now_ms);
    // The destination the estimate carries (none without a route).
    void on_destination(std::optional<Point> destination, int64_t now_ms);

    const std::deque<Point>& waypoints() const { return waypoints_; }

private:
    // A changed route shows in the estimate one step later, or later still: estimates that
    // were on their way meanwhile carry the old destination and must not undo the change.
    static constexpr int64_t kSettleMs = 1000;

    struct Command {
        int8_t action;
        Point point;
    };
    std::map<int64_t, Command> unanswered_;
    std::deque<int64_t> unanswered_order_;
    std::deque<Point> waypoints_;
    std::optional<std::optional<Point>> awaiting_;  // the head a change makes the estimate show
    int64_t changed_ms_ = 0;
};

}  // namespace diddy::panel
