#pragma once
// A fleet as the page shows it (docs/control-panel.md, "The fleet"): the traffic component's
// robots (DIDDY_TRAFFIC_STATUS) with each one's estimate, true pose and planned route from its
// own channels (DIDDY_PHYSICAL_STATE/NAME, ...), and the dispatcher's tasks and batteries
// (DIDDY_DISPATCHER_STATUS). Nothing is shown until a traffic or dispatcher status is heard: a
// panel without a fleet on its bus is the one-robot panel it always was.

#include "freshness.hpp"
#include "lane_stations.hpp"

#include <diddy/dispatcher_status_t.hpp>
#include <diddy/ground_truth_t.hpp>
#include <diddy/physical_state_t.hpp>
#include <diddy/route_t.hpp>
#include <diddy/traffic_status_t.hpp>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace diddy::panel {

class FleetView {
public:
    // More robots than this are not followed: a fleet that large needs another view.
    static constexpr std::size_t kMaxRobots = 64;

    void on_traffic_status(const traffic_status_t& status, int64_t now_ms);
    void on_dispatcher_status(const dispatcher_status_t& status, int64_t now_ms);
    // A robot's own channels; a robot not named by traffic or the dispatcher is ignored, and so
    // is a name no robot may have (diddy/robot_name.hpp).
    void on_estimate(const std::string& robot, const physical_state_t& state, int64_t now_ms);
    void on_truth(const std::string& robot, const ground_truth_t& truth, int64_t now_ms);
    void on_route(const std::string& robot, const route_t& route, int64_t now_ms);

    // Whether a traffic or dispatcher status was ever heard.
    bool heard() const { return traffic_ || dispatcher_; }
    // The robots traffic and the dispatcher name, whose channels the panel listens to.
    std::set<std::string> robots() const;
    // The stations a task may name; empty when the lanes file is not known or cannot be read.
    std::vector<std::string> stations() const { return lanes_.stations(); }
    // The state's "fleet": null before heard(); else the robots, the tasks, the counts, the
    // lane graph's places, and the freshness of traffic and the dispatcher.
    nlohmann::json to_json(int64_t now_ms, int64_t quiet_after_ms) const;

private:
    struct Robot {
        std::optional<physical_state_t> estimate;
        std::optional<ground_truth_t> truth;
        std::optional<route_t> route;
        Heard estimate_heard, truth_heard, route_heard;
    };
    void follow(const std::string& name);  // a robot a status names
    Robot* robot(const std::string& name);
    nlohmann::json robot_json(const std::string& name, const Robot& robot, int64_t now_ms,
                              int64_t quiet_after_ms) const;

    std::optional<traffic_status_t> traffic_;
    std::optional<dispatcher_status_t> dispatcher_;
    Heard traffic_heard_, dispatcher_heard_;
    std::map<std::string, Robot> robots_;
    LaneStations lanes_;
};

}  // namespace diddy::panel
