#include "planning_from_config.hpp"

#include "map_error.hpp"  // diddy::map's
#include "map_file.hpp"

namespace diddy::pathfinder {

PlanningSettings planning_from_config(const Config& config, const StartPose& start) {
    PlanningSettings planning;
    planning.footprint.length =
        config.get<double>("footprint_length_m", planning.footprint.length, between(0.01, 10.0));
    planning.footprint.width = config.get<double>("footprint_width_m", planning.footprint.width, between(0.01, 10.0));
    planning.costmap.inflation_radius_m =
        config.get<double>("inflation_radius_m", planning.costmap.inflation_radius_m, between(0.0, 10.0));
    planning.costmap.cost_scaling_per_m =
        config.get<double>("cost_scaling_per_m", planning.costmap.cost_scaling_per_m, above(0.0));
    planning.costmap.allow_unknown = config.get<bool>("allow_unknown", planning.costmap.allow_unknown);
    planning.costmap.lethal_radius_m =
        config.get<double>("lethal_radius_m", planning.costmap.lethal_radius_m, between(0.0, 5.0));
    planning.costmap.map_echo_tolerance_m =
        config.get<double>("map_echo_tolerance_m", planning.costmap.map_echo_tolerance_m, between(0.0, 1.0));
    planning.planner.cost_weight = config.get<double>("cost_weight", planning.planner.cost_weight, between(0.0, 100.0));
    planning.max_range_m = config.get<double>("range_max_m", planning.max_range_m, between(0.1, 10.0));
    planning.max_leg_m = config.get<double>("max_leg_m", planning.max_leg_m, between(0.05, 100.0));
    planning.map_file = config.get<std::string>("map", "");
    if (planning.map_file.empty()) return planning;
    try {
        auto grid = std::make_shared<const map::OccupancyGrid>(map::load_map(planning.map_file));
        map::check_start_pose(*grid, planning.footprint, {start.x, start.y, start.bearing_deg});
        planning.map = std::move(grid);
    } catch (const map::MapError& error) {
        throw ConfigError("config [" + config.section() + "] map = \"" + planning.map_file + "\": " + error.what());
    }
    return planning;
}

SafetySettings safety_from_config(const Config& config) {
    SafetySettings safety;
    safety.stop_within_m = config.get<double>("safety_stop_m", safety.stop_within_m, between(0.0, 4.0));
    safety.ahead_within_deg = config.get<double>("safety_ahead_deg", safety.ahead_within_deg, between(0.0, 90.0));
    safety.fresh_for_us = config.get<int64_t>("safety_fresh_ms", safety.fresh_for_us / 1000, duration_ms()) * 1000;
    return safety;
}

MapLocalisationSettings localisation_from_config(const Config& config, double max_range_m) {
    MapLocalisationSettings localisation;
    localisation.enabled = config.get<bool>("localise", localisation.enabled);
    localisation.range_sd_m = config.get<double>("localise_range_sd_m", localisation.range_sd_m, between(0.001, 1.0));
    localisation.gate_sd = config.get<double>("localise_gate_sd", localisation.gate_sd, between(0.5, 100.0));
    localisation.expected.grazing_limit_deg = config.get<double>(
        "localise_grazing_limit_deg", localisation.expected.grazing_limit_deg, between(0.0, 90.0));
    localisation.expected.max_range_m = max_range_m;
    auto& relocalise = localisation.relocalise;
    relocalise.after_refusals = static_cast<int>(
        config.get<int64_t>("relocalise_after_refusals", relocalise.after_refusals, between(0, 1000)));
    relocalise.step_m = config.get<double>("relocalise_step_m", relocalise.step_m, between(0.001, 1.0));
    return localisation;
}

BackOffSettings back_off_from_config(const Config& config, double braking_mps2) {
    BackOffSettings back_off;
    back_off.back_off_m = config.get<double>("back_off_m", back_off.back_off_m, between(0.0, 1.0));
    back_off.clear_ahead_m = config.get<double>("back_off_clear_m", back_off.clear_ahead_m, between(0.0, 4.0));
    back_off.tries = static_cast<int>(config.get<int64_t>("back_off_tries", back_off.tries, at_least(1)));
    back_off.braking_mps2 = braking_mps2;
    return back_off;
}

}  // namespace diddy::pathfinder
