#include "fleet_traffic.hpp"

#include "lane_routes.hpp"

#include <diddy/bearing.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace diddy::traffic {

namespace {

constexpr std::size_t kAnswersKept = 256;
// A lane corner is passed this near (a pathfinder stops within its aim, 0.05 m by default, of a
// corner before it turns); past it on the next lane counts too.
constexpr double kCornerReachM = 0.06;
// Granted more but with no destination this long: its pathfinder dropped the move (a grant takes
// a message's hop to arrive, a hop between hosts included).
constexpr int64_t kDroppedAfterUs = 1'000'000;
// What a corner on the way adds to a robot's time to a node, as metres of lane: a DiddyBorg
// stops, turns on the spot (about 4 s for a right angle) and takes about 8 s to reach its
// 0.08 m/s again, some 0.6 m of driving.
constexpr double kCornerAsM = 0.6;
// A robot stands at its stop line for one that would be sooner at most this long: one that
// drives but does not come (a pathfinder stuck turning, say) never stops the other for good.
constexpr int64_t kGiveWayAtMostUs = 10'000'000;
// A robot driving that comes no farther than this from where it stood makes no progress: more
// than a turn on the spot moves its centre, less than a few seconds of driving.
constexpr double kProgressM = 0.05;

std::string at_text(double x, double y) { return fmt::format("({:.2f}, {:.2f})", x, y); }

std::string seconds_text(int64_t us) { return fmt::format("{:.1f} s", static_cast<double>(us) / 1e6); }

}  // namespace

std::string state_name(RobotState state) {
    switch (state) {
        case RobotState::unknown: return "unknown";
        case RobotState::idle: return "idle";
        case RobotState::moving: return "moving";
        case RobotState::held: return "held";
        case RobotState::failed: return "failed";
    }
    return "unknown";
}

FleetTraffic::FleetTraffic(const LaneGraph& graph, TrafficSettings settings, int64_t start_utime)
    : graph_(graph), settings_(std::move(settings)), recover_until_(start_utime + settings_.recover_us) {
    for (const std::string& name : settings_.robots) {
        Robot robot;
        robot.name = name;
        robot.sent.robot = name;
        robots_.push_back(std::move(robot));
    }
    blocked_by_.assign(static_cast<std::size_t>(graph_.size()), -1);
}

FleetTraffic::Robot* FleetTraffic::find(const std::string& name) {
    for (Robot& robot : robots_) {
        if (robot.name == name) return &robot;
    }
    return nullptr;
}

int FleetTraffic::index_of(const Robot& robot) const { return static_cast<int>(&robot - robots_.data()); }

bool FleetTraffic::recovering(int64_t now_utime) const { return now_utime < recover_until_; }

std::string FleetTraffic::where(const Robot& robot) const {
    return robot.route.empty() ? at_text(robot.x, robot.y)
                               : graph_.node(robot.route.front()).name + " " + at_text(robot.x, robot.y);
}

void FleetTraffic::heard_all(int64_t now_utime) {
    for (Robot& robot : robots_) {
        if (robot.reported) robot.heard_utime = now_utime;
    }
}

void FleetTraffic::observe(const std::string& name, double x, double y, bool has_destination, int64_t utime) {
    Robot* robot = find(name);
    if (!robot || !std::isfinite(x) || !std::isfinite(y)) return;
    robot->x = x;
    robot->y = y;
    robot->heard_utime = utime;
    robot->has_destination = has_destination;
    if (robot->failed) {
        robot->failed = false;
        robot->message.clear();
        events_.push_back(robot->name + " answers again at " + where(*robot) + ": it drives with the others again");
    }
    if (!robot->reported || robot->route.empty()) {  // joins the lanes once it comes near one
        const bool first = !robot->reported;
        robot->reported = true;
        const auto nearest = graph_.nearest(x, y);
        if (nearest && graph_.distance_to(*nearest, x, y) <= settings_.join_m) {
            robot->route = {*nearest};
            robot->granted = 0;
            robot->message.clear();
        } else if (first) {
            robot->message = fmt::format("stands at {}, {:.2f} m from the nearest lane node{}: start it within "
                                         "join_m {:.2f} m of a node of {}",
                                         at_text(x, y), nearest ? graph_.distance_to(*nearest, x, y) : 0.0,
                                         nearest ? " " + graph_.node(*nearest).name : "", settings_.join_m,
                                         graph_.source());
            events_.push_back(robot->name + " " + robot->message);
        }
    }
}

std::optional<std::string> FleetTraffic::refusal_for_a_move(const Robot& robot) const {
    if (!robot.reported) {
        return robot.name + " has not reported where it is (DIDDY_PHYSICAL_STATE/" + robot.name +
               "): is its pathfinder running, with traffic = true and robot = \"" + robot.name + "\"?";
    }
    if (robot.failed) {
        return robot.name + " stopped answering at " + where(robot) +
               ": bring its pathfinder back (diddy-ctl list shows why it stopped)";
    }
    if (robot.route.empty()) return robot.name + " " + robot.message;
    return std::nullopt;
}

bool FleetTraffic::closed_by_failed(int node) const {
    const int owner = blocked_by_[static_cast<std::size_t>(node)];
    return owner >= 0 && out_of_traffic(robots_[static_cast<std::size_t>(owner)]);
}

std::optional<int> FleetTraffic::goal_of(const std::string& place, double x, double y, std::string* why,
                                         std::string* note) const {
    if (!place.empty()) {
        const auto node = graph_.find(place);
        if (!node) {
            std::string places;
            for (const LaneNode& candidate : graph_.nodes()) {
                if (!candidate.place.empty()) places += (places.empty() ? "" : ", ") + candidate.name;
            }
            *why = "no place or node \"" + place + "\" on " + graph_.source() + ": the places are " + places +
                   " (or give x y: the nearest node)";
            return std::nullopt;
        }
        if (graph_.node(*node).box) {
            *why = place + " is at a fork, a merge or a crossing, where no robot stops: choose a node beside it";
            return std::nullopt;
        }
        return node;
    }
    if (!std::isfinite(x) || !std::isfinite(y)) {
        *why = "the goal " + at_text(x, y) + " is not a point: give a place or x y in metres";
        return std::nullopt;
    }
    const auto node = graph_.nearest(x, y, true);
    if (!node) {
        *why = "no node of " + graph_.source() + " may be stopped at";
        return std::nullopt;
    }
    *note = fmt::format(" (the lane node nearest {}, {:.2f} m from it)", at_text(x, y), graph_.distance_to(*node, x, y));
    return node;
}

MoveAnswer FleetTraffic::move(const std::string& name, const std::string& place, double x, double y,
                              int64_t request_id, int64_t now_utime, int64_t stay_us) {
    if (const auto earlier = answered_.find(request_id); request_id != 0 && earlier != answered_.end()) {
        return earlier->second;
    }
    MoveAnswer answer;
    const auto remember = [&](MoveAnswer given) {
        if (request_id != 0) {
            answered_[request_id] = given;
            while (answered_.size() > kAnswersKept) answered_.erase(answered_.begin());
        }
        return given;
    };
    Robot* robot = find(name);
    if (!robot) {
        std::string names;
        for (const Robot& known : robots_) names += (names.empty() ? "" : ", ") + known.name;
        answer.message = "no robot \"" + name + "\" in this traffic component's fleet: its robots are " + names +
                         " (robots in its config)";
        return remember(answer);
    }
    if (auto why = refusal_for_a_move(*robot)) {
        answer.message = "refused: " + *why;
        return remember(answer);
    }
    std::string why, note;
    const auto goal = goal_of(place, x, y, &why, &note);
    if (!goal) {
        answer.message = "refused: " + why;
        return remember(answer);
    }
    const std::string goal_name = graph_.node(*goal).name;
    if (closed_by_failed(*goal)) {
        const Robot& failed = robots_[static_cast<std::size_t>(blocked_by_[static_cast<std::size_t>(*goal)])];
        answer.message = "refused: " + goal_name + " is where " + failed.name +
                         " stopped answering: choose another goal, or bring " + failed.name + " back";
        return remember(answer);
    }
    const int from = robot->route[static_cast<std::size_t>(robot->granted)];
    const auto route = shortest_route(graph_, from, *goal, [&](int node) { return closed_by_failed(node); });
    if (!route) {
        answer.message = "refused: no way from " + graph_.node(from).name + " to " + goal_name +
                         " along the lanes: a failed robot blocks every way (traffic status names it)";
        return remember(answer);
    }
    robot->route.resize(static_cast<std::size_t>(robot->granted) + 1);
    robot->route.insert(robot->route.end(), route->nodes.begin() + 1, route->nodes.end());
    robot->move_id = request_id;
    robot->finished_move = 0;
    robot->stay_us = std::max<int64_t>(0, stay_us);
    robot->stay_until = -1;
    robot->arrived = false;
    robot->message.clear();
    robot->in_the_way_since = -1;
    ++moves_;
    (void)now_utime;
    answer.accepted = true;
    answer.goal = goal_name;
    answer.route_m = distance_along(*robot, static_cast<int>(robot->route.size()) - 1);
    answer.message = fmt::format("{} to {}{}: {:.2f} m along the lanes", name, goal_name, note, answer.route_m);
    events_.push_back("move " + std::to_string(request_id) + ": " + answer.message);
    return remember(answer);
}

MoveAnswer FleetTraffic::cancel(const std::string& name, int64_t request_id, int64_t now_utime) {
    if (const auto earlier = answered_.find(request_id); request_id != 0 && earlier != answered_.end()) {
        return earlier->second;
    }
    MoveAnswer answer = cancel_now(name, request_id, now_utime);
    if (request_id != 0) {
        answered_[request_id] = answer;
        while (answered_.size() > kAnswersKept) answered_.erase(answered_.begin());
    }
    return answer;
}

MoveAnswer FleetTraffic::cancel_now(const std::string& name, int64_t request_id, int64_t /*now_utime*/) {
    MoveAnswer answer;
    Robot* robot = find(name);
    if (!robot) {
        answer.message = "no robot \"" + name + "\" in this traffic component's fleet";
        return answer;
    }
    if (robot->move_id == 0 || robot->arrived) {
        answer.accepted = true;
        answer.message = name + " has no move: it stands";
        return answer;
    }
    // Keep what is granted up to the first node it may stop at: it was told it could go there.
    int keep = std::min<int>(robot->granted, 1);
    while (keep < robot->granted && graph_.node(robot->route[static_cast<std::size_t>(keep)]).box) ++keep;
    robot->route.resize(static_cast<std::size_t>(keep) + 1);
    robot->granted = keep;
    robot->move_id = 0;  // it still drives to that node, and stands there
    robot->finished_move = 0;
    robot->arrived = keep == 0;
    answer.accepted = true;
    answer.goal = graph_.node(robot->route.back()).name;
    answer.message = name + " stops at " + answer.goal + " (move " + std::to_string(request_id) + " cancelled)";
    events_.push_back(answer.message);
    return answer;
}

double FleetTraffic::distance_along(const Robot& robot, int until) const {
    if (robot.route.empty()) return 0.0;
    double length = graph_.distance_to(robot.route.front(), robot.x, robot.y);
    for (int i = 1; i <= until && i < static_cast<int>(robot.route.size()); ++i) {
        length += graph_.distance(robot.route[static_cast<std::size_t>(i - 1)], robot.route[static_cast<std::size_t>(i)]);
    }
    return length;
}

void FleetTraffic::detect_stuck(Robot& robot, int64_t now) {
    // It moves on once its way is granted: neither arrived nor held at its stop line.
    const bool driving = !robot.arrived && robot.held_since < 0 && robot.route.size() >= 2;
    const bool progressed = std::hypot(robot.x - robot.still_x, robot.y - robot.still_y) > kProgressM;
    if (robot.stuck && (progressed || !driving)) {  // it moved, or its move ended (a cancel, say)
        robot.stuck = false;
        robot.message.clear();
        events_.push_back(robot.name + (progressed ? " moves again at " : " has no move to drive now at ") +
                          where(robot) + ": it is in traffic with the others again");
    }
    if (!driving || progressed || robot.still_since < 0) {
        robot.still_x = robot.x;
        robot.still_y = robot.y;
        robot.still_since = driving ? now : -1;
        return;
    }
    if (robot.stuck || settings_.stuck_after_us <= 0 || now - robot.still_since < settings_.stuck_after_us) return;
    robot.stuck = true;
    robot.message = "no progress for " + seconds_text(now - robot.still_since) + " with its way granted: stuck at " +
                    at_text(robot.x, robot.y) + " (its pathfinder says why: diddy-ctl list), where it stands is " +
                    "closed to the others until it moves";
    events_.push_back(robot.name + " " + robot.message);
}

void FleetTraffic::detect_failures(int64_t now) {
    for (Robot& robot : robots_) {
        if (robot.reported && !robot.failed) detect_stuck(robot, now);
        if (!robot.reported || robot.failed || now - robot.heard_utime <= settings_.silent_after_us) continue;
        robot.failed = true;
        robot.message = "no state for " + seconds_text(now - robot.heard_utime) + ": stopped answering at " +
                        at_text(robot.x, robot.y) + ", where it stands is closed to the others";
        events_.push_back(robot.name + " " + robot.message);
    }
}

bool FleetTraffic::turns_at(const Robot& robot, int i) const {
    const LaneNode& before = graph_.node(robot.route[static_cast<std::size_t>(i - 1)]);
    const LaneNode& node = graph_.node(robot.route[static_cast<std::size_t>(i)]);
    const LaneNode& after = graph_.node(robot.route[static_cast<std::size_t>(i + 1)]);
    return turn_at_deg(before.x, before.y, node.x, node.y, after.x, after.y) > 10.0;
}

void FleetTraffic::advance(Robot& robot, int64_t now) {
    // The farthest granted node the robot has reached or passed (it may have passed several
    // since the last tick: after traffic was away, say). Passed: beyond it towards the next
    // node, on that line, not beside a corner.
    const auto passed = [&](int i) {
        const LaneNode& node = graph_.node(robot.route[static_cast<std::size_t>(i)]);
        const double distance = std::hypot(robot.x - node.x, robot.y - node.y);
        // Where the route turns the robot drives to the node itself before it turns: dropped
        // from the grant any sooner, the robot would head for the next node across the corner.
        const bool corner = i + 1 < static_cast<int>(robot.route.size()) && turns_at(robot, i);
        if (distance <= (corner ? kCornerReachM : settings_.reach_m)) return true;
        if (i + 1 >= static_cast<int>(robot.route.size()) || i + 1 > robot.granted) return false;
        const LaneNode& after = graph_.node(robot.route[static_cast<std::size_t>(i + 1)]);
        const double dx = after.x - node.x, dy = after.y - node.y;
        const double length = std::hypot(dx, dy);
        const double along = ((robot.x - node.x) * dx + (robot.y - node.y) * dy) / length;
        const double across = std::abs((robot.x - node.x) * dy - (robot.y - node.y) * dx) / length;
        return along > 0.0 && along < length && across <= settings_.reach_m;
    };
    for (int i = robot.granted; i >= 1; --i) {
        if (!passed(i)) continue;
        robot.route.erase(robot.route.begin(), robot.route.begin() + i);
        robot.granted -= i;
        break;
    }
    if (!robot.arrived && robot.route.size() == 1 &&
        graph_.distance_to(robot.route.front(), robot.x, robot.y) <= settings_.reach_m) {
        robot.arrived = true;
        robot.finished_move = robot.move_id;
        robot.stay_until = now + robot.stay_us;
        if (robot.move_id > 0) {
            ++arrivals_;
            events_.push_back(robot.name + " arrived at " + graph_.node(robot.route.front()).name + " (move " +
                              std::to_string(robot.move_id) + ")");
        }
        robot.move_id = 0;
    }
}

void FleetTraffic::notice_dropped_move(Robot& robot, int64_t now) {
    const bool at_stop_line = distance_along(robot, robot.granted) <= settings_.reach_m + 0.05;
    if (robot.arrived || robot.granted == 0 || robot.has_destination || at_stop_line) {
        robot.undriven_since = -1;
        return;
    }
    if (robot.undriven_since < 0) robot.undriven_since = now;
    if (now - robot.undriven_since < kDroppedAfterUs) return;  // a grant on its way to it
    robot.route.resize(1);
    robot.granted = 0;
    robot.arrived = true;
    robot.finished_move = 0;
    robot.undriven_since = -1;
    robot.message = "its pathfinder dropped move " + std::to_string(robot.move_id) +
                    " (a CANCEL, or a turn it gave up): it stands; send it again with diddy-ctl --robot " + robot.name +
                    " move";
    robot.move_id = 0;
    events_.push_back(robot.name + " " + robot.message);
}

void FleetTraffic::hold(Robot& robot) {
    robot.held.clear();
    if (!robot.reported) return;
    for (int i = 0; i <= robot.granted && i < static_cast<int>(robot.route.size()); ++i) {
        robot.held.push_back(robot.route[static_cast<std::size_t>(i)]);
    }
    for (int node = 0; node < graph_.size(); ++node) {
        if (graph_.distance_to(node, robot.x, robot.y) <= settings_.release_m) robot.held.push_back(node);
    }
}

void FleetTraffic::mark_blocks() {
    std::fill(blocked_by_.begin(), blocked_by_.end(), -1);
    for (const Robot& robot : robots_) {
        for (int node : robot.held) {
            blocked_by_[static_cast<std::size_t>(node)] = index_of(robot);
            for (int other : graph_.node(node).conflicts) blocked_by_[static_cast<std::size_t>(other)] = index_of(robot);
        }
    }
}

void FleetTraffic::replan_around_failures() {
    for (Robot& robot : robots_) {
        if (out_of_traffic(robot) || robot.arrived || robot.route.size() < 2) continue;
        bool crosses = false;
        for (std::size_t i = static_cast<std::size_t>(robot.granted) + 1; i < robot.route.size(); ++i) {
            crosses = crosses || closed_by_failed(robot.route[i]);
        }
        if (!crosses) continue;
        const int from = robot.route[static_cast<std::size_t>(robot.granted)];
        const auto detour = shortest_route(graph_, from, robot.route.back(), [&](int node) { return closed_by_failed(node); });
        if (!detour) {
            const std::string text = "no way to " + graph_.node(robot.route.back()).name +
                                     " but past a failed robot: it waits (cancel the move, or bring the robot back)";
            if (robot.message != text) events_.push_back(robot.name + ": " + text);
            robot.message = text;
            continue;
        }
        robot.route.resize(static_cast<std::size_t>(robot.granted) + 1);
        robot.route.insert(robot.route.end(), detour->nodes.begin() + 1, detour->nodes.end());
        robot.message = "planned round a failed robot";
        events_.push_back(robot.name + " routed round a failed robot: " + fmt::format("{:.2f}", detour->length_m) +
                          " m from " + graph_.node(from).name + " to " + graph_.node(robot.route.back()).name);
    }
}

double FleetTraffic::time_to_as_m(const Robot& robot, int until) const {
    // Ahead of the robot only: distance_along() goes back to the node it last passed first,
    // which is right for a stop line kept ahead, and wrong for who comes sooner.
    if (until <= 0) return 0.0;
    const LaneNode& next = graph_.node(robot.route[1]);
    double metres = std::hypot(next.x - robot.x, next.y - robot.y);
    const int last = static_cast<int>(robot.route.size()) - 1;
    for (int i = 1; i < until && i < last; ++i) {
        metres += graph_.distance(robot.route[static_cast<std::size_t>(i)], robot.route[static_cast<std::size_t>(i + 1)]);
        if (turns_at(robot, i)) metres += kCornerAsM;
    }
    return metres;
}

int FleetTraffic::sooner_through(const Robot& robot, int from, int until, int64_t now) const {
    if (!settings_.sooner_first || (robot.held_since >= 0 && now - robot.held_since >= kGiveWayAtMostUs)) return -1;
    const auto shares = [&](int mine, int theirs) {
        const auto& conflicts = graph_.node(mine).conflicts;
        return mine == theirs || std::find(conflicts.begin(), conflicts.end(), theirs) != conflicts.end();
    };
    int sooner = -1;
    double soonest = std::numeric_limits<double>::infinity();
    for (const Robot& other : robots_) {
        if (&other == &robot || out_of_traffic(other) || !other.reported || other.arrived || other.held_since >= 0 ||
            other.blocker >= 0)
            continue;
        const int last = static_cast<int>(other.route.size()) - 1;
        for (int j = other.granted + 1; j <= last; ++j) {
            const int theirs = other.route[static_cast<std::size_t>(j)];
            int mine = -1;
            for (int i = from; i <= until && mine < 0; ++i) {
                if (shares(robot.route[static_cast<std::size_t>(i)], theirs)) mine = i;
            }
            if (mine < 0) continue;
            const double mine_m = time_to_as_m(robot, mine), theirs_m = time_to_as_m(other, j);
            if ((theirs_m < mine_m || (theirs_m == mine_m && other.name < robot.name)) && theirs_m < soonest) {
                sooner = index_of(other);
                soonest = theirs_m;
            }
            break;  // the first space they share decides
        }
    }
    return sooner;
}

void FleetTraffic::extend(Robot& robot, int64_t now) {
    const int me = index_of(robot);
    const int last = static_cast<int>(robot.route.size()) - 1;
    robot.blocker = -1;
    while (robot.granted < last && distance_along(robot, robot.granted) < settings_.lookahead_m) {
        int stop = robot.granted + 1;  // the next node it may stop at: past every box
        while (stop < last && graph_.node(robot.route[static_cast<std::size_t>(stop)]).box) ++stop;
        int blocker = -1;
        for (int i = robot.granted + 1; i <= stop && blocker < 0; ++i) {
            const int owner = blocked_by_[static_cast<std::size_t>(robot.route[static_cast<std::size_t>(i)])];
            if (owner >= 0 && owner != me) blocker = owner;
        }
        if (blocker < 0) blocker = sooner_through(robot, robot.granted + 1, stop, now);
        if (blocker >= 0) {
            robot.blocker = blocker;
            break;
        }
        for (int i = robot.granted + 1; i <= stop; ++i) {
            const int node = robot.route[static_cast<std::size_t>(i)];
            robot.held.push_back(node);
            blocked_by_[static_cast<std::size_t>(node)] = me;
            for (int other : graph_.node(node).conflicts) blocked_by_[static_cast<std::size_t>(other)] = me;
        }
        robot.granted = stop;
    }
    // Held: waiting at its stop line for space another robot has.
    const bool at_stop_line = distance_along(robot, robot.granted) <= settings_.reach_m + 0.05;
    if (robot.blocker >= 0 && at_stop_line) {
        if (robot.held_since < 0) robot.held_since = now;
        robot.longest_hold_s =
            std::max(robot.longest_hold_s, static_cast<double>(now - robot.held_since) / 1e6);
    } else {
        robot.held_since = -1;  // driving, or following a robot that gives way as it goes
    }
}

void FleetTraffic::send_idle_robots_to_park(int64_t now) {
    for (Robot& idle : robots_) {
        if (idle.failed || !idle.arrived || idle.route.empty()) continue;
        // In the way as soon as another's stop line cannot move on for its space, while that one
        // still drives up: sent off then, the idle robot has started and left before the other
        // comes to its stop line (a DiddyBorg takes some 8 s to its speed).
        bool in_the_way = false;
        for (const Robot& other : robots_) in_the_way = in_the_way || other.blocker == index_of(idle);
        if (!in_the_way) {
            idle.in_the_way_since = -1;
            continue;
        }
        if (idle.in_the_way_since < 0) idle.in_the_way_since = now;
        if (now - idle.in_the_way_since < settings_.yield_after_us) continue;
        if (now < idle.stay_until) continue;  // loading, say: the move said it stays
        // The nearest parking place no one holds or goes to; else the nearest free stop node
        // off every other robot's route.
        std::set<int> wanted;
        for (const Robot& other : robots_) {
            if (&other != &idle) wanted.insert(other.route.begin(), other.route.end());
        }
        std::optional<LaneRoute> best;
        for (int pass = 0; pass < 2 && !best; ++pass) {
            for (int node = 0; node < graph_.size(); ++node) {
                const LaneNode& candidate = graph_.node(node);
                if (candidate.box || node == idle.route.front() || wanted.contains(node)) continue;
                if (pass == 0 && candidate.place != "parking") continue;
                const int owner = blocked_by_[static_cast<std::size_t>(node)];
                if (owner >= 0 && owner != index_of(idle)) continue;
                auto route = shortest_route(graph_, idle.route.front(), node, [&](int n) { return closed_by_failed(n); });
                if (route && (!best || route->length_m < best->length_m)) best = std::move(route);
            }
        }
        if (!best) continue;
        idle.route = best->nodes;
        idle.granted = 0;
        idle.move_id = -(++parking_moves_);
        idle.finished_move = 0;
        idle.stay_us = 0;
        idle.arrived = false;
        idle.in_the_way_since = -1;
        idle.message = "sent to " + graph_.node(best->nodes.back()).name + ", out of the way";
        events_.push_back(idle.name + " stood idle in another robot's way for " + seconds_text(settings_.yield_after_us) +
                          ": " + idle.message);
    }
}

void FleetTraffic::find_deadlocks() {
    std::vector<std::vector<int>> cycles;
    for (const Robot& start : robots_) {
        std::vector<int> chain{index_of(start)};
        int at = start.blocker;
        while (at >= 0 && robots_[static_cast<std::size_t>(at)].held_since >= 0 &&
               std::find(chain.begin(), chain.end(), at) == chain.end()) {
            chain.push_back(at);
            at = robots_[static_cast<std::size_t>(at)].blocker;
        }
        if (at == index_of(start) && start.held_since >= 0) {
            std::sort(chain.begin(), chain.end());
            if (std::find(cycles.begin(), cycles.end(), chain) == cycles.end()) cycles.push_back(chain);
        }
    }
    for (const auto& cycle : cycles) {
        if (std::find(known_deadlocks_.begin(), known_deadlocks_.end(), cycle) != known_deadlocks_.end()) continue;
        ++deadlocks_;
        std::string names;
        for (int index : cycle) names += (names.empty() ? "" : ", ") + robots_[static_cast<std::size_t>(index)].name;
        events_.push_back("deadlock: " + names + " wait for each other in a ring (more robots than the graph's bound, or a failed one in it): "
                          "docs/traffic.md says what to do");
    }
    known_deadlocks_ = cycles;
}

TrafficGrant FleetTraffic::grant_of(const Robot& robot) const {
    TrafficGrant grant;
    grant.robot = robot.name;
    grant.grant_id = robot.sent.grant_id;
    if (robot.failed || robot.route.empty()) return grant;  // stand still
    if (robot.arrived) {
        if (robot.finished_move == 0) return grant;
        const LaneNode& goal = graph_.node(robot.route.front());
        grant.move_id = robot.finished_move;
        grant.to_goal = true;
        grant.points.emplace_back(goal.x, goal.y);
        return grant;
    }
    grant.move_id = robot.move_id;
    const int last = static_cast<int>(robot.route.size()) - 1;
    grant.to_goal = robot.granted == last;
    for (int i = std::min(1, last); i <= robot.granted; ++i) {
        const LaneNode& node = graph_.node(robot.route[static_cast<std::size_t>(i)]);
        grant.points.emplace_back(node.x, node.y);
    }
    return grant;
}

std::vector<TrafficGrant> FleetTraffic::tick(int64_t now_utime) {
    detect_failures(now_utime);
    for (Robot& robot : robots_) {
        if (!robot.failed) {
            advance(robot, now_utime);
            notice_dropped_move(robot, now_utime);
        }
        hold(robot);
    }
    mark_blocks();
    std::vector<TrafficGrant> changed;
    if (recovering(now_utime)) {
        // Started without its state: every robot that reports is told to stand (what it was
        // granted before is not known), and nothing more is granted until the recovery ends.
        for (Robot& robot : robots_) {
            if (!robot.reported || robot.sent.grant_id > 0) continue;
            robot.sent = TrafficGrant{robot.name, 0, 1, false, {}};
            changed.push_back(robot.sent);
        }
        return changed;
    }
    replan_around_failures();
    // The robot waiting longest asks first; then by name, so that a run is the same each time.
    std::vector<Robot*> order;
    for (Robot& robot : robots_) {
        if (!robot.failed && !robot.route.empty()) order.push_back(&robot);
    }
    std::stable_sort(order.begin(), order.end(), [](const Robot* a, const Robot* b) {
        const int64_t wa = a->held_since < 0 ? std::numeric_limits<int64_t>::max() : a->held_since;
        const int64_t wb = b->held_since < 0 ? std::numeric_limits<int64_t>::max() : b->held_since;
        return wa != wb ? wa < wb : a->name < b->name;
    });
    for (Robot* robot : order) extend(*robot, now_utime);
    send_idle_robots_to_park(now_utime);
    find_deadlocks();
    for (Robot& robot : robots_) {
        TrafficGrant grant = grant_of(robot);
        if (grant.points == robot.sent.points && grant.to_goal == robot.sent.to_goal && grant.move_id == robot.sent.move_id &&
            robot.sent.grant_id > 0)
            continue;
        grant.grant_id = robot.sent.grant_id + 1;
        robot.sent = grant;
        changed.push_back(grant);
    }
    return changed;
}

std::vector<TrafficGrant> FleetTraffic::grants() const {
    std::vector<TrafficGrant> all;
    for (const Robot& robot : robots_) {
        if (robot.sent.grant_id > 0) all.push_back(robot.sent);
    }
    return all;
}

std::vector<RobotView> FleetTraffic::robots(int64_t now_utime) const {
    std::vector<RobotView> views;
    for (const Robot& robot : robots_) {
        RobotView view;
        view.name = robot.name;
        view.longest_hold_s = robot.longest_hold_s;
        view.message = robot.message;
        view.move_id = robot.move_id;
        if (!robot.route.empty()) view.node = graph_.node(robot.route.front()).name;
        if (!robot.arrived && !robot.route.empty()) view.goal = graph_.node(robot.route.back()).name;
        if (!robot.reported) {
            view.state = RobotState::unknown;
        } else if (out_of_traffic(robot)) {
            view.state = RobotState::failed;
        } else if (robot.arrived) {
            view.state = RobotState::idle;
        } else if (robot.held_since >= 0) {
            view.state = RobotState::held;
            view.held_s = static_cast<double>(now_utime - robot.held_since) / 1e6;
            if (robot.blocker >= 0) view.held_by = robots_[static_cast<std::size_t>(robot.blocker)].name;
        } else {
            view.state = RobotState::moving;
        }
        views.push_back(std::move(view));
    }
    return views;
}

std::vector<std::string> FleetTraffic::take_events() { return std::exchange(events_, {}); }

}  // namespace diddy::traffic
