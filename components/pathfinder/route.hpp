#pragma once
// The route (the thesis's CommandHandler, with a queue instead of one destination): the
// waypoints still to reach, in order, each checked against the arena before it is accepted.

#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace diddy::pathfinder {

// The actions of command_t (pathfinder_component.cpp checks they match).
namespace route_action {
inline constexpr int go_to = 1;   // replaces the route with one waypoint
inline constexpr int append = 2;  // queues a waypoint
inline constexpr int cancel = 3;  // clears the route: the robot brakes and stops
}  // namespace route_action

struct Waypoint {
    double x = 0.0;  // m, east
    double y = 0.0;  // m, north
    // The command that queued it (command_t.request_id; 0 = none): the arrival is claimed
    // for it (physical_state_t.arrival_request_id), so a sender knows it was its goal.
    int64_t request_id = 0;
    // A corner of the planned route on the way to the goal (a planning pathfinder's, with a
    // map), not a goal of its own: reaching it claims no arrival.
    bool via = false;
    // A via where the way turns (a traffic grant's corner of a lane): reached as a goal is, within
    // the aim, not passed early like a planner's corner, whose route cuts no corner of a wall.
    // It claims no arrival either.
    bool corner = false;

    bool operator==(const Waypoint&) const = default;
};

// What the pathfinder says of the last waypoint it reached (physical_state_t.arrival_*): a
// sender waiting for its goal (diddy-ctl goto --wait) believes an arrival only from this.
struct ArrivalClaim {
    int64_t request_id = 0;  // the reached waypoint's command (0 = queued without one)
    bool known = true;       // false: it stopped where it believes the waypoint is, but cannot know it arrived
    std::string problem;     // why it cannot know, with the fix (when !known)

    bool operator==(const ArrivalClaim&) const = default;
};

// Where the robot may be sent; bounds included.
struct Arena {
    double min_x = 0.0;
    double min_y = 0.0;
    double max_x = 10.0;
    double max_y = 10.0;

    // False for NaN and infinity too.
    bool contains(double x, double y) const;
    // "x [0, 10] y [0, 10]"
    std::string describe() const;
};

struct RouteCommand {
    int action = 0;  // one of route_action
    double x = 0.0;
    double y = 0.0;
    int64_t request_id = 0;  // the sender's, echoed in the answer; 0 = none
    bool via = false;        // a planner's corner on the way (Waypoint::via)
    bool corner = false;     // a via reached exactly (Waypoint::corner)
};

// What a traffic component lets the robot drive (traffic_grant_t): the points ahead, the stop
// line last, which is the move's goal when to_goal.
struct TrafficGrant {
    int64_t move_id = 0;
    bool to_goal = false;
    std::vector<std::pair<double, double>> points;

    bool operator==(const TrafficGrant&) const = default;
};

struct CommandOutcome {
    bool accepted = false;
    std::string message;  // what was done, or exactly why not
};

class Route {
public:
    Route(const Arena& arena, std::size_t max_waypoints);

    // GOTO, APPEND or CANCEL. A refused command leaves the route as it was.
    CommandOutcome apply(const RouteCommand& command);

    // The waypoint the robot is heading for; none when the route is empty.
    std::optional<Waypoint> destination() const;
    // Drops the destination once it is reached; the next waypoint becomes the destination.
    void pop_destination();

    const std::deque<Waypoint>& waypoints() const { return waypoints_; }
    const Arena& arena() const { return arena_; }

private:
    std::optional<std::string> refusal(const char* action, double x, double y) const;
    std::string size_text() const;

    Arena arena_;
    std::size_t max_waypoints_;
    std::deque<Waypoint> waypoints_;
};

}  // namespace diddy::pathfinder
