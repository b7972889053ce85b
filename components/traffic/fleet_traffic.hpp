#pragma once
// The traffic component's logic, free of the bus: where each robot of a fleet is on the lane
// graph, its route, and its grant, the lane nodes ahead of it it may drive to (docs/traffic.md).
//
// - A robot holds the nodes from where it is to its stop line, and those its centre is near.
//   No node is granted to a robot while another holds it or a node in conflict with it.
// - A stop line is never put on a box (a fork, a merge, a crossing): a robot crosses a box only
//   with room beyond it, so a waiting robot never blocks another lane. Robots waiting for the
//   same node are served in the order they began to wait.
// - Space that a driving robot not yet granted it would reach sooner (corners counted) goes to
//   that robot first; a robot that waits is never waited for, so this adds no ring of waits.
// - A robot that stops reporting its state is failed: where it stood stays held, and the routes
//   of the others are planned around it. So is a robot stuck: driving, its way granted, and no
//   progress for stuck_after_us (its pathfinder stopped short of a wall it did not expect, say);
//   it keeps its grant, and drives with the others again once it moves. An idle robot in
//   another's way is sent to park.
// - It decides nothing from the wall clock: every call takes the time, so a lockstep run is
//   the same each time.

#include "lane_graph.hpp"
#include "traffic_settings.hpp"

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace diddy::traffic {

struct TrafficGrant {
    std::string robot;
    int64_t move_id = 0;   // 0: no move, stand still
    int64_t grant_id = 0;  // +1 at each change of this robot's grant
    bool to_goal = false;    // the last point is the move's goal
    std::vector<std::pair<double, double>> points;  // ahead of the robot, the stop line last
};

struct MoveAnswer {
    bool accepted = false;
    std::string message;  // the route taken, or exactly why not, with the fix
    std::string goal;     // the goal node's name
    double route_m = 0.0;
};

enum class RobotState { unknown, idle, moving, held, failed };

struct RobotView {
    std::string name;
    RobotState state = RobotState::unknown;
    std::string node;
    std::string goal;
    int64_t move_id = 0;
    std::string held_by;
    double held_s = 0.0;
    double longest_hold_s = 0.0;
    std::string message;
};

class FleetTraffic {
public:
    // `recovering`: a start without saved state grants nothing for settings.recover_us.
    FleetTraffic(const LaneGraph& graph, TrafficSettings settings, int64_t start_utime);

    // The robot's estimated position (its pathfinder's DIDDY_PHYSICAL_STATE/NAME), and whether its
    // pathfinder has a destination: one that drops its route (a CANCEL, a turn given up) while
    // granted more ends the move, and the robot stands where it is, idle.
    void observe(const std::string& robot, double x, double y, bool has_destination, int64_t utime);
    // Every robot reported as heard now: after a stop, whose silence is traffic's own.
    void heard_all(int64_t now_utime);
    // A move to a place or node by name, else to the stop node nearest (x, y). A resend of a
    // request_id gets the first answer again. `stay_us`: the robot stands at the goal this long
    // once there (a task's loading), and is not sent out of another's way before then.
    MoveAnswer move(const std::string& robot, const std::string& place, double x, double y, int64_t request_id,
                    int64_t now_utime, int64_t stay_us = 0);
    MoveAnswer cancel(const std::string& robot, int64_t request_id, int64_t now_utime);

    // Works out every robot's grant at this time: the grants that changed.
    std::vector<TrafficGrant> tick(int64_t now_utime);
    // Every robot's grant as it stands, for the resend that a pathfinder started late catches.
    std::vector<TrafficGrant> grants() const;
    std::vector<RobotView> robots(int64_t now_utime) const;
    // What happened since the last call, one line each, for the log.
    std::vector<std::string> take_events();

    bool recovering(int64_t now_utime) const;
    int64_t moves() const { return moves_; }
    int64_t arrivals() const { return arrivals_; }
    int64_t deadlocks() const { return deadlocks_; }
    const LaneGraph& graph() const { return graph_; }

    // The routes, grants and counts as text (JSON), and back: a reload, or a restart after a
    // crash, goes on where it was. restore() refuses a state saved on another graph or fleet.
    std::string save() const;
    std::optional<std::string> restore(const std::string& saved, int64_t now_utime);

private:
    struct Robot {
        std::string name;
        bool reported = false;
        double x = 0.0;
        double y = 0.0;
        int64_t heard_utime = 0;
        bool failed = false;
        bool stuck = false;          // reports, but makes no progress on its granted way: closed as a failed one
        double still_x = 0.0;        // where it stood when it last made progress
        double still_y = 0.0;
        int64_t still_since = -1;    // driving, its way granted, within kProgressM of still_x, still_y since
        std::vector<int> route;  // from the node it is at (or last passed) to its goal
        int granted = 0;         // the index in route of its stop line
        int64_t move_id = 0;     // > 0 a client's move, < 0 traffic's own (parking), 0 none
        bool arrived = true;     // the move's goal reached (or no move)
        // The move whose goal it reached: its grant stays the goal, which the robot drives on to
        // until its own pathfinder says it is there (traffic's reach_m is wider than its aim).
        int64_t finished_move = 0;
        int64_t stay_us = 0;        // the move's: how long it stands at the goal once there
        int64_t stay_until = -1;    // arrived: not sent out of another's way before this
        int64_t grant_id = 0;
        std::vector<int> held;
        int64_t held_since = -1;  // stopped at its stop line, waiting, since
        int blocker = -1;         // the robot whose space it waits for
        double longest_hold_s = 0.0;
        int64_t in_the_way_since = -1;  // idle, and holding what another's stop line needs next, since
        int64_t undriven_since = -1;    // granted more, but its pathfinder has no destination, since
        bool has_destination = false;
        std::string message;
        TrafficGrant sent;  // the grant as last worked out
    };

    MoveAnswer cancel_now(const std::string& name, int64_t request_id, int64_t now_utime);
    Robot* find(const std::string& name);
    int index_of(const Robot& robot) const;
    std::optional<std::string> refusal_for_a_move(const Robot& robot) const;
    std::optional<int> goal_of(const std::string& place, double x, double y, std::string* why, std::string* note) const;
    bool closed_by_failed(int node) const;
    void detect_failures(int64_t now);
    // A robot that reports but does not move on its granted way (FleetTraffic's fourth rule).
    void detect_stuck(Robot& robot, int64_t now);
    // Failed or stuck: what it holds is closed to the others.
    static bool out_of_traffic(const Robot& robot) { return robot.failed || robot.stuck; }
    void advance(Robot& robot, int64_t now);
    void notice_dropped_move(Robot& robot, int64_t now);
    // Whether the robot's route turns at its i-th node (0 < i < its last).
    bool turns_at(const Robot& robot, int i) const;
    void hold(Robot& robot);
    void mark_blocks();
    void replan_around_failures();
    // How long the robot takes to its route's node `until`, as metres: the lane's length there,
    // and kCornerAsM for each corner on the way.
    double time_to_as_m(const Robot& robot, int until) const;
    // Another robot, driving and not yet granted it, that would reach the space of this robot's
    // route nodes from..until (or space in conflict with it) sooner: it goes first. -1 none,
    // and none once the robot has stood at its stop line for it kGiveWayAtMostUs.
    int sooner_through(const Robot& robot, int from, int until, int64_t now) const;
    void extend(Robot& robot, int64_t now);
    void send_idle_robots_to_park(int64_t now);
    void find_deadlocks();
    TrafficGrant grant_of(const Robot& robot) const;
    double distance_along(const Robot& robot, int until) const;
    std::string where(const Robot& robot) const;

    LaneGraph graph_;
    TrafficSettings settings_;
    std::vector<Robot> robots_;
    std::vector<int> blocked_by_;  // per node: the robot holding it or a node in conflict, -1 none
    int64_t recover_until_ = 0;
    int64_t moves_ = 0;
    int64_t arrivals_ = 0;
    int64_t deadlocks_ = 0;
    int64_t parking_moves_ = 0;
    std::vector<std::vector<int>> known_deadlocks_;
    std::map<int64_t, MoveAnswer> answered_;  // request_id -> answer, the last few
    std::vector<std::string> events_;
};

std::string state_name(RobotState state);

}  // namespace diddy::traffic
