#include "settings_from_config.hpp"

#include <diddy/channels.hpp>

namespace diddy::pathfinder {

ComponentSettings settings_from_config(const diddy::Config& config) {
    ComponentSettings settings;
    PathfinderSettings& logic = settings.logic;
    logic.estimator.start_x = config.get<double>("start_x", 1.0);
    logic.estimator.start_y = config.get<double>("start_y", 1.0);
    logic.estimator.start_bearing_deg = config.get<double>("start_bearing_deg", 90.0);

    NavigationSettings& navigation = logic.navigation;
    navigation.destination_margin_m = config.get<double>("destination_margin_m", 0.10, diddy::above(0.0));
    navigation.bearing_margin_deg = config.get<double>("bearing_margin_deg", 5.0, {0.0, 180.0, false, false});
    navigation.aim_margin_deg =
        config.get<double>("aim_margin_deg", 1.0, {0.0, navigation.bearing_margin_deg, false, true});
    navigation.moving_threshold_mps = config.get<double>("moving_threshold_mps", 0.001, diddy::above(0.0));

    logic.standstill.still_acceleration_mps2 =
        config.get<double>("still_acceleration_mps2", 0.01, diddy::at_least(0.0));
    logic.standstill.still_after_us = config.get<int64_t>("still_after_ms", 500, diddy::duration_ms()) * 1000;

    logic.arena.min_x = config.get<double>("arena_min_x", 0.0);
    logic.arena.min_y = config.get<double>("arena_min_y", 0.0);
    logic.arena.max_x = config.get<double>("arena_max_x", 10.0, diddy::above(logic.arena.min_x));
    logic.arena.max_y = config.get<double>("arena_max_y", 10.0, diddy::above(logic.arena.min_y));
    logic.max_route_waypoints =
        static_cast<std::size_t>(config.get<int64_t>("max_route_waypoints", 1000, diddy::at_least(1)));
    logic.limits.max_acceleration_mps2 = config.get<double>("max_acceleration_mps2", 100.0, diddy::above(0.0));
    logic.group_by_utime = config.get<bool>("group_by_utime", true);
    logic.stale_after_us = config.get<int64_t>("stale_after_ms", 500, diddy::duration_ms()) * 1000;
    logic.max_ahead_us = config.get<int64_t>("max_ahead_ms", 1000, diddy::duration_ms()) * 1000;
    logic.max_behind_us = config.get<int64_t>("max_behind_ms", 10000, diddy::duration_ms()) * 1000;
    settings.stale_check_period_ms = config.get<int64_t>("stale_check_period_ms", 50, diddy::duration_ms());

    settings.measurement_channel = config.get<std::string>("measurement_channel", channel::measurement);
    settings.command_channel = config.get<std::string>("command_channel", channel::command);
    settings.physical_state_channel = config.get<std::string>("physical_state_channel", channel::physical_state);
    settings.commit_channel = config.get<std::string>("commit_channel", channel::db_commit);
    settings.whiteboard = config.get_choice("source", "whiteboard", {"whiteboard", "direct"}) == "whiteboard";
    settings.database = config.get<std::string>("database", "diddy-whiteboard.db");
    return settings;
}

}  // namespace diddy::pathfinder
