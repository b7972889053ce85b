#pragma once
// A fleet of kinematic robots for the traffic logic's tests: each drives its latest grant's
// points at a constant speed, turning on the spot, and stops at the last; the traffic logic
// ticks every 100 ms of the run's time. The run watches every pair of footprints.

#include "fleet_traffic.hpp"

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace diddy::traffic::testing {

struct KinematicRobot {
    std::string name;
    double x = 0.0;
    double y = 0.0;
    double bearing_deg = 0.0;
    bool reporting = true;  // false: it has failed, silent (and stands)
    bool follows = true;    // false: its pathfinder dropped the move: it ignores grants, and stands
    bool blocked = false;   // true: it takes its grants and reports, but does not move (a wall ahead)
    std::vector<std::pair<double, double>> points;  // the grant it drives
};

class KinematicFleet {
public:
    // Robots start at the named nodes of the graph.
    KinematicFleet(const LaneGraph& graph, std::vector<std::pair<std::string, std::string>> robots_at,
                   TrafficSettings settings = {});

    MoveAnswer move(const std::string& robot, const std::string& place, int64_t stay_us = 0);
    // Runs until `done` or until `seconds` of run time have passed; false on the timeout.
    bool run_until(double seconds, const std::function<bool()>& done);
    bool arrived(const std::string& robot, const std::string& place) const;
    bool idle(const std::string& robot) const;
    KinematicRobot& robot(const std::string& name);
    FleetTraffic& traffic() { return *traffic_; }
    // Runs `seconds` with the traffic logic away (stopped): no states reach it, no grants leave it.
    void run_without_traffic(double seconds);
    // A new traffic logic in place of the old, from its saved state or (empty) from nothing.
    void restart_traffic(const std::string& saved);

    int overlaps() const { return overlaps_; }            // steps where two footprints overlapped
    double nearest_m() const { return nearest_m_; }        // the nearest two robots' centres came
    double longest_hold_s() const;
    int64_t now() const { return now_; }
    std::vector<std::string> events;

private:
    void step(double dt);

    const LaneGraph& graph_;
    TrafficSettings settings_;
    std::unique_ptr<FleetTraffic> traffic_;
    std::vector<KinematicRobot> robots_;
    int64_t now_ = 1'000'000;
    int64_t next_tick_ = 0;
    int64_t request_ = 0;
    int overlaps_ = 0;
    double nearest_m_ = 1e9;
};

}  // namespace diddy::traffic::testing
