// FleetTraffic's saved state: what a reload, or a restart after a crash, needs to go on where
// it was. Positions are not saved: the robots report them again within one state's period.
#include "fleet_traffic.hpp"

#include <nlohmann/json.hpp>

namespace diddy::traffic {

std::string FleetTraffic::save() const {
    nlohmann::json saved;
    saved["version"] = 1;
    saved["graph"] = graph_.fingerprint();
    saved["moves"] = moves_;
    saved["arrivals"] = arrivals_;
    saved["deadlocks"] = deadlocks_;
    saved["parking_moves"] = parking_moves_;
    nlohmann::json robots = nlohmann::json::array();
    for (const Robot& robot : robots_) {
        robots.push_back({{"name", robot.name},
                          {"route", robot.route},
                          {"granted", robot.granted},
                          {"move_id", robot.move_id},
                          {"arrived", robot.arrived},
                          {"stay_us", robot.stay_us},
                          {"stay_until", robot.stay_until},
                          {"grant_id", robot.sent.grant_id},
                          {"longest_hold_s", robot.longest_hold_s}});
    }
    saved["robots"] = robots;
    nlohmann::json answered = nlohmann::json::array();
    for (const auto& [id, answer] : answered_) {
        answered.push_back({{"id", id}, {"accepted", answer.accepted}, {"message", answer.message},
                            {"goal", answer.goal}, {"route_m", answer.route_m}});
    }
    saved["answered"] = answered;
    return saved.dump();
}

std::optional<std::string> FleetTraffic::restore(const std::string& text, int64_t now_utime) {
    try {
        const nlohmann::json saved = nlohmann::json::parse(text);
        if (saved.at("version").get<int>() != 1) return "a saved state of version " + saved.at("version").dump() + ", not 1";
        if (saved.at("graph").get<std::uint64_t>() != graph_.fingerprint()) {
            return "the state was saved on another lane graph than " + graph_.source() + ": it starts afresh";
        }
        std::vector<Robot> restored = robots_;
        for (const auto& entry : saved.at("robots")) {
            Robot* robot = nullptr;
            for (Robot& candidate : restored) {
                if (candidate.name == entry.at("name").get<std::string>()) robot = &candidate;
            }
            if (!robot) continue;  // a robot taken out of the fleet
            robot->route = entry.at("route").get<std::vector<int>>();
            for (int node : robot->route) {
                if (node < 0 || node >= graph_.size()) return "a saved route leaves the graph";
            }
            robot->granted = std::min<int>(entry.at("granted").get<int>(), static_cast<int>(robot->route.size()) - 1);
            robot->granted = std::max(robot->granted, 0);
            robot->move_id = entry.at("move_id").get<int64_t>();
            robot->arrived = entry.at("arrived").get<bool>();
            robot->stay_us = entry.value("stay_us", int64_t{0});       // not in a state saved before it existed
            robot->stay_until = entry.value("stay_until", int64_t{-1});
            robot->sent.grant_id = entry.at("grant_id").get<int64_t>();
            robot->longest_hold_s = entry.at("longest_hold_s").get<double>();
            // Where it was is where it stands until it reports: its route's first node.
            robot->reported = !robot->route.empty();
            robot->heard_utime = now_utime;
            if (!robot->route.empty()) {
                robot->x = graph_.node(robot->route.front()).x;
                robot->y = graph_.node(robot->route.front()).y;
            }
        }
        std::map<int64_t, MoveAnswer> answered;
        for (const auto& entry : saved.at("answered")) {
            answered[entry.at("id").get<int64_t>()] = {entry.at("accepted").get<bool>(), entry.at("message").get<std::string>(),
                                                       entry.at("goal").get<std::string>(), entry.at("route_m").get<double>()};
        }
        robots_ = std::move(restored);
        answered_ = std::move(answered);
        moves_ = saved.at("moves").get<int64_t>();
        arrivals_ = saved.at("arrivals").get<int64_t>();
        deadlocks_ = saved.at("deadlocks").get<int64_t>();
        parking_moves_ = saved.at("parking_moves").get<int64_t>();
        recover_until_ = now_utime;  // it knows what it granted: no wait
        return std::nullopt;
    } catch (const nlohmann::json::exception& error) {
        return std::string("the saved state does not read: ") + error.what();
    }
}

}  // namespace diddy::traffic
