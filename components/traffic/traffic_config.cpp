#include "traffic_config.hpp"

#include <diddy/robot_name.hpp>

#include <set>

namespace diddy::traffic {

TrafficSettings traffic_settings_from_config(const Config& config) {
    TrafficSettings settings;
    const std::string section = "config [" + config.section() + "] ";
    settings.lanes = config.get<std::string>("lanes", "");
    settings.robots = config.get_strings("robots", {});
    if (settings.lanes.empty() != settings.robots.empty()) {  // neither: it idles
        throw ConfigError(section + (settings.lanes.empty()
                                         ? "needs lanes = \"FILE\" with its robots: the lane graph the fleet drives "
                                           "on, e.g. lanes = \"maps/warehouse.lanes.toml\" (docs/traffic.md)"
                                         : "needs robots = [\"r1\", ...] with its lanes: the names of the robots it "
                                           "drives"));
    }
    std::set<std::string> seen;
    for (const std::string& robot : settings.robots) {
        if (const std::string problem = robot_name_problem(robot); !problem.empty()) {
            throw ConfigError(section + "robots: " + problem);
        }
        if (!seen.insert(robot).second) throw ConfigError(section + "robots: \"" + robot + "\" is named twice");
    }
    settings.lookahead_m = config.get<double>("lookahead_m", settings.lookahead_m, between(0.2, 10.0));
    settings.reach_m = config.get<double>("reach_m", settings.reach_m, between(0.01, 1.0));
    settings.release_m = config.get<double>("release_m", settings.release_m, between(0.05, 2.0));
    settings.join_m = config.get<double>("join_m", settings.join_m, between(0.01, 5.0));
    settings.sooner_first = config.get<bool>("sooner_first", settings.sooner_first);
    settings.silent_after_us = config.get<int64_t>("silent_after_ms", settings.silent_after_us / 1000, duration_ms()) * 1000;
    settings.stuck_after_us =
        config.get<int64_t>("stuck_after_ms", settings.stuck_after_us / 1000, between(0, 86'400'000)) * 1000;
    settings.yield_after_us = config.get<int64_t>("yield_after_ms", settings.yield_after_us / 1000, duration_ms()) * 1000;
    settings.recover_us = config.get<int64_t>("recover_ms", settings.recover_us / 1000, duration_ms()) * 1000;
    settings.tick_us = config.get<int64_t>("tick_ms", settings.tick_us / 1000, between(10, 10'000)) * 1000;
    return settings;
}

}  // namespace diddy::traffic
