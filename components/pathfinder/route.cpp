#include "route.hpp"

#include "text.hpp"

#include <cmath>

namespace diddy::pathfinder {

bool Arena::contains(double x, double y) const {
    // NaN fails every comparison, so it is outside.
    return x >= min_x && x <= max_x && y >= min_y && y <= max_y;
}

std::string Arena::describe() const {
    return "x [" + number_text(min_x) + ", " + number_text(max_x) + "] y [" + number_text(min_y) + ", " +
           number_text(max_y) + "]";
}

Route::Route(const Arena& arena, std::size_t max_waypoints) : arena_(arena), max_waypoints_(max_waypoints) {}

std::string Route::size_text() const {
    return std::to_string(waypoints_.size()) + (waypoints_.size() == 1 ? " waypoint" : " waypoints");
}

std::optional<std::string> Route::refusal(const char* action, double x, double y) const {
    const std::string point = "(" + number_text(x) + ", " + number_text(y) + ")";
    if (!std::isfinite(x) || !std::isfinite(y)) {
        return std::string("refused ") + action + " " + point + ": the destination must be finite numbers; route kept (" +
               size_text() + ")";
    }
    if (!arena_.contains(x, y)) {
        return std::string("refused ") + action + " " + point + ": outside the arena " + arena_.describe() +
               "; route kept (" + size_text() + ")";
    }
    return std::nullopt;
}

CommandOutcome Route::apply(const RouteCommand& command) {
    switch (command.action) {
        case route_action::go_to: {
            if (auto why = refusal("GOTO", command.x, command.y)) {
                return {false, *why};
            }
            waypoints_.clear();
            waypoints_.push_back({command.x, command.y, command.request_id, command.via, command.corner});
            return {true, "GOTO (" + number_text(command.x) + ", " + number_text(command.y) +
                              ") accepted: the route is this one waypoint"};
        }
        case route_action::append: {
            if (auto why = refusal("APPEND", command.x, command.y)) {
                return {false, *why};
            }
            if (waypoints_.size() >= max_waypoints_) {
                return {false, "refused APPEND (" + number_text(command.x) + ", " + number_text(command.y) +
                                   "): the route is full (" + size_text() +
                                   ", max_route_waypoints); route kept"};
            }
            waypoints_.push_back({command.x, command.y, command.request_id, command.via, command.corner});
            return {true, "APPEND (" + number_text(command.x) + ", " + number_text(command.y) + ") accepted: route has " +
                              size_text()};
        }
        case route_action::cancel: {
            const std::string dropped = size_text();
            waypoints_.clear();
            return {true, "CANCEL accepted: dropped the route (" + dropped + "); the robot brakes and stops"};
        }
        default:
            return {false, "refused command with unknown action " + std::to_string(command.action) +
                               " (expected GOTO=1, APPEND=2 or CANCEL=3); route kept (" + size_text() + ")"};
    }
}

std::optional<Waypoint> Route::destination() const {
    if (waypoints_.empty()) {
        return std::nullopt;
    }
    return waypoints_.front();
}

void Route::pop_destination() {
    if (!waypoints_.empty()) {
        waypoints_.pop_front();
    }
}

}  // namespace diddy::pathfinder
