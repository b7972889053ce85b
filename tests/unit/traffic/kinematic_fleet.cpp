#include "kinematic_fleet.hpp"

#include "footprint.hpp"

#include <cmath>
#include <numbers>

namespace diddy::traffic::testing {

namespace {
constexpr double kSpeed = 0.08;          // m/s, the DiddyBorg's cruise
constexpr double kTurnDegPerS = 23.0;     // its turn on the spot
constexpr int64_t kStepUs = 10'000;
const map::Footprint kFootprint{0.24, 0.20};
}  // namespace

KinematicFleet::KinematicFleet(const LaneGraph& graph, std::vector<std::pair<std::string, std::string>> robots_at,
                               TrafficSettings settings)
    : graph_(graph), settings_(std::move(settings)) {
    settings_.robots.clear();
    for (const auto& [name, node] : robots_at) {
        settings_.robots.push_back(name);
        const LaneNode& at = graph.node(*graph.find(node));
        KinematicRobot robot;
        robot.name = name;
        robot.x = at.x;
        robot.y = at.y;
        robots_.push_back(std::move(robot));
    }
    settings_.recover_us = 0;
    traffic_ = std::make_unique<FleetTraffic>(graph_, settings_, now_);
    for (const auto& robot : robots_) traffic_->observe(robot.name, robot.x, robot.y, false, now_);
}

KinematicRobot& KinematicFleet::robot(const std::string& name) {
    for (auto& robot : robots_) {
        if (robot.name == name) return robot;
    }
    throw std::out_of_range(name);
}

MoveAnswer KinematicFleet::move(const std::string& robot, const std::string& place, int64_t stay_us) {
    return traffic_->move(robot, place, 0.0, 0.0, ++request_, now_, stay_us);
}

void KinematicFleet::restart_traffic(const std::string& saved) {
    traffic_ = std::make_unique<FleetTraffic>(graph_, settings_, now_);
    if (!saved.empty()) {
        if (auto why = traffic_->restore(saved, now_)) throw std::runtime_error(*why);
    }
}

bool KinematicFleet::arrived(const std::string& robot, const std::string& place) const {
    const LaneNode& node = graph_.node(*graph_.find(place));
    for (const auto& candidate : robots_) {
        if (candidate.name == robot) return std::hypot(candidate.x - node.x, candidate.y - node.y) < 0.01 && idle(robot);
    }
    return false;
}

bool KinematicFleet::idle(const std::string& robot) const {
    for (const RobotView& view : traffic_->robots(now_)) {
        if (view.name == robot) return view.state == RobotState::idle;
    }
    return false;
}

double KinematicFleet::longest_hold_s() const {
    double longest = 0.0;
    for (const RobotView& view : traffic_->robots(now_)) longest = std::max(longest, view.longest_hold_s);
    return longest;
}

void KinematicFleet::step(double dt) {
    for (auto& robot : robots_) {
        if (!robot.reporting || robot.blocked || robot.points.empty()) continue;
        auto [tx, ty] = robot.points.front();
        const double dx = tx - robot.x, dy = ty - robot.y;
        const double distance = std::hypot(dx, dy);
        if (distance < 1e-9) {
            robot.points.erase(robot.points.begin());
            continue;
        }
        const double want = std::atan2(dx, dy) * 180.0 / std::numbers::pi;
        double turn = std::remainder(want - robot.bearing_deg, 360.0);
        if (std::abs(turn) > 1e-6) {  // turn on the spot first
            const double most = kTurnDegPerS * dt;
            robot.bearing_deg += std::clamp(turn, -most, most);
            continue;
        }
        const double go = std::min(distance, kSpeed * dt);
        robot.x += dx / distance * go;
        robot.y += dy / distance * go;
        if (go >= distance) robot.points.erase(robot.points.begin());
    }
    for (std::size_t i = 0; i < robots_.size(); ++i) {
        for (std::size_t j = i + 1; j < robots_.size(); ++j) {
            const auto& a = robots_[i];
            const auto& b = robots_[j];
            nearest_m_ = std::min(nearest_m_, std::hypot(a.x - b.x, a.y - b.y));
            if (map::footprints_overlap(kFootprint, {a.x, a.y, a.bearing_deg}, {b.x, b.y, b.bearing_deg})) ++overlaps_;
        }
    }
}

void KinematicFleet::run_without_traffic(double seconds) {
    const int64_t end = now_ + static_cast<int64_t>(seconds * 1e6);
    while (now_ < end) {
        step(static_cast<double>(kStepUs) / 1e6);
        now_ += kStepUs;
    }
    next_tick_ = now_;
}

bool KinematicFleet::run_until(double seconds, const std::function<bool()>& done) {
    const int64_t end = now_ + static_cast<int64_t>(seconds * 1e6);
    while (now_ < end) {
        if (now_ >= next_tick_) {
            for (const auto& robot : robots_) {
                // Like a pathfinder: a destination while it has a grant's points to drive.
                if (robot.reporting) traffic_->observe(robot.name, robot.x, robot.y, !robot.points.empty(), now_);
            }
            for (const TrafficGrant& grant : traffic_->tick(now_)) {
                auto& robot = this->robot(grant.robot);
                if (robot.follows) robot.points = grant.points;
            }
            for (auto& line : traffic_->take_events()) events.push_back(std::move(line));
            next_tick_ = now_ + settings_.tick_us;
            if (done()) return true;
        }
        step(static_cast<double>(kStepUs) / 1e6);
        now_ += kStepUs;
    }
    return done();
}

}  // namespace diddy::traffic::testing
