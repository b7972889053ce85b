#include "route_mirror.hpp"

#include <diddy/command_t.hpp>

#include <algorithm>

namespace diddy::panel {

void RouteMirror::on_command(int64_t request_id, int8_t action, Point point) {
    if (unanswered_.count(request_id) != 0) return;  // a resend keeps its id
    unanswered_[request_id] = {action, point};
    unanswered_order_.push_back(request_id);
    while (unanswered_order_.size() > 64) {
        unanswered_.erase(unanswered_order_.front());
        unanswered_order_.pop_front();
    }
}

void RouteMirror::on_reply(int64_t request_id, bool accepted, int64_t now_ms) {
    const auto found = unanswered_.find(request_id);
    if (found == unanswered_.end()) return;  // not seen, or answered already (by another pathfinder)
    const Command command = found->second;
    unanswered_.erase(found);
    unanswered_order_.erase(std::find(unanswered_order_.begin(), unanswered_order_.end(), request_id));
    if (!accepted) return;
    switch (command.action) {
        case command_t::GOTO: waypoints_ = {command.point}; break;
        case command_t::APPEND: waypoints_.push_back(command.point); break;
        case command_t::CANCEL: waypoints_.clear(); break;
        default: return;
    }
    awaiting_ = waypoints_.empty() ? std::optional<Point>() : std::optional<Point>(waypoints_.front());
    changed_ms_ = now_ms;
}

void RouteMirror::on_destination(std::optional<Point> destination, int64_t now_ms) {
    if (awaiting_) {
        if (*awaiting_ != destination && now_ms - changed_ms_ < kSettleMs) return;  // from before the change
        awaiting_.reset();
    }
    if (!destination) {
        waypoints_.clear();  // finished or cancelled
        return;
    }
    const auto head = std::find(waypoints_.begin(), waypoints_.end(), *destination);
    if (head == waypoints_.end()) {
        waypoints_ = {*destination};  // a route set before the panel listened: its head is all it knows
    } else {
        waypoints_.erase(waypoints_.begin(), head);  // the ones before it are reached
    }
}

}  // namespace diddy::panel
