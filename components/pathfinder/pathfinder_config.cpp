#include "pathfinder_config.hpp"

#include "calibration_file.hpp"
#include "planning_from_config.hpp"
#include "text.hpp"

#include <diddy/channels.hpp>
#include <diddy/robot_name.hpp>

#include <filesystem>

namespace diddy::pathfinder {
namespace {

std::string curve_text(const calibration::PowerCurve& curve, const char* unit) {
    std::string text;
    for (std::size_t i = 0; i < curve.power_percent.size(); ++i) {
        text += (i ? ", " : "") + number_text(curve.value[i]) + " " + unit + " at " + number_text(curve.power_percent[i]) + " %";
    }
    return text;
}

// The fused estimator's motor model: the thesis's constants, replaced by the robot's calibration
// (diddy-ctl calibrate speed, calibrate rotation) where the calibration file has it.
std::string read_motor_model(const diddy::Config& config, MotorModelSettings& motor) {
    motor.speed_mps = {{100.0}, {config.get<double>("top_speed_mps", 0.08, diddy::above(0.0))}};
    motor.rotation_dps = {{100.0}, {config.get<double>("rotation_dps", 23.0, diddy::above(0.0))}};
    motor.acceleration_mps2 = config.get<double>("motor_acceleration_mps2", 0.01, diddy::above(0.0));
    motor.braking_mps2 = config.get<double>("motor_braking_mps2", 0.04, diddy::above(0.0));
    motor.time_constant_s =
        static_cast<double>(config.get<int64_t>("motor_time_constant_ms", 100, diddy::duration_ms())) / 1000.0;
    const auto file = config.get<std::string>("calibration_file", "");
    std::string speed = "top_speed_mps " + number_text(motor.speed_mps.value[0]);
    std::string rotation = "rotation_dps " + number_text(motor.rotation_dps.value[0]);
    if (!file.empty()) {
        const std::filesystem::path path = std::filesystem::absolute(file);
        std::optional<calibration::MotionCalibration> found;
        try {
            if (const auto root = calibration::read_calibration_file(path)) {
                found = calibration::motion_calibration(*root, config.section(), path);
            }
        } catch (const calibration::CalibrationFileError& error) {
            throw diddy::ConfigError(error.what());
        }
        const std::string table = path.string() + " [" + config.section() + ".";
        if (found && found->speed_mps) {
            motor.speed_mps = *found->speed_mps;
            speed = table + "speed]: " + curve_text(motor.speed_mps, "m/s");
        } else {
            speed += " (uncalibrated: `diddy-ctl calibrate speed` measures it)";
        }
        if (found && found->rotation_dps) {
            motor.rotation_dps = *found->rotation_dps;
            rotation = table + "rotation]: " + curve_text(motor.rotation_dps, "deg/s");
        } else {
            rotation += " (uncalibrated: `diddy-ctl calibrate rotation` measures it)";
        }
    }
    return "speed " + speed + "; rotation " + rotation;
}

void read_fused(const diddy::Config& config, FusedSettings& fused) {
    fused.accel_noise_mps2 = config.get<double>("accel_noise_mps2", fused.accel_noise_mps2, diddy::above(0.0));
    fused.compass_noise_deg = config.get<double>("compass_noise_deg", fused.compass_noise_deg, diddy::above(0.0));
    fused.start_position_sd_m = config.get<double>("start_position_sd_m", fused.start_position_sd_m, diddy::above(0.0));
    fused.accel_bias_sd_mps2 = config.get<double>("accel_bias_sd_mps2", fused.accel_bias_sd_mps2, diddy::above(0.0));
    fused.speed_scale_sd = config.get<double>("speed_scale_sd", fused.speed_scale_sd, diddy::above(0.0));
    fused.turn_rate_sd_dps = config.get<double>("turn_rate_sd_dps", fused.turn_rate_sd_dps, diddy::above(0.0));
    fused.motor_field_sd_ut = config.get<double>("motor_field_sd_ut", fused.motor_field_sd_ut, diddy::at_least(0.0));
    fused.horizontal_field_ut = config.get<double>("horizontal_field_ut", fused.horizontal_field_ut, diddy::above(0.0));
    fused.still_spread_mps2 = config.get<double>("still_spread_mps2", fused.still_spread_mps2, diddy::above(0.0));
}

}  // namespace

ComponentSettings settings_from_config(const diddy::Config& config, const std::string& robot) {
    ComponentSettings settings;
    PathfinderSettings& logic = settings.logic;
    EstimatorSettings& estimator = logic.estimator;
    estimator.start.x = config.get<double>("start_x", 1.0);
    estimator.start.y = config.get<double>("start_y", 1.0);
    estimator.start.bearing_deg = config.get<double>("start_bearing_deg", 90.0);
    estimator.kind = config.get_choice("estimator", "fused", {"fused", "dead_reckoning"}) == "fused"
                         ? EstimatorKind::fused
                         : EstimatorKind::dead_reckoning;
    settings.motor_model = read_motor_model(config, estimator.fused.motor);
    read_fused(config, estimator.fused);

    NavigationSettings& navigation = logic.navigation;
    navigation.destination_margin_m = config.get<double>("destination_margin_m", 0.10, diddy::above(0.0));
    navigation.bearing_margin_deg = config.get<double>("bearing_margin_deg", 5.0, {0.0, 180.0, false, false});
    navigation.aim_margin_deg =
        config.get<double>("aim_margin_deg", 1.0, {0.0, navigation.bearing_margin_deg, false, true});
    navigation.moving_threshold_mps = config.get<double>("moving_threshold_mps", 0.001, diddy::above(0.0));

    logic.standstill.still_acceleration_mps2 =
        config.get<double>("still_acceleration_mps2", 0.01, diddy::at_least(0.0));
    logic.standstill.still_after_us = config.get<int64_t>("still_after_ms", 500, diddy::duration_ms()) * 1000;
    estimator.fused.still_after_us = logic.standstill.still_after_us;
    const double aim_radius_m = config.get<double>("aim_radius_m", navigation.destination_margin_m / 2.0,
                                                   {0.0, navigation.destination_margin_m, false, true});
    if (estimator.kind == EstimatorKind::fused) {
        navigation.stop_braking_mps2 = estimator.fused.motor.braking_mps2;
        navigation.aim_radius_m = aim_radius_m;
    }
    navigation.arrival_sigmas = config.get<double>("arrival_sigmas", 2.0, diddy::above(0.0));
    navigation.via_radius_m = config.get<double>("via_radius_m", navigation.via_radius_m, diddy::between(0.01, 1.0));
    logic.max_lateness_us = config.get<int64_t>("max_lateness_ms", 250, diddy::between(0, 10000)) * 1000;

    logic.arena.min_x = config.get<double>("arena_min_x", 0.0);
    logic.arena.min_y = config.get<double>("arena_min_y", 0.0);
    logic.arena.max_x = config.get<double>("arena_max_x", 10.0, diddy::above(logic.arena.min_x));
    logic.arena.max_y = config.get<double>("arena_max_y", 10.0, diddy::above(logic.arena.min_y));
    logic.max_route_waypoints =
        static_cast<std::size_t>(config.get<int64_t>("max_route_waypoints", 1000, diddy::at_least(1)));
    logic.limits.max_acceleration_mps2 = config.get<double>("max_acceleration_mps2", 100.0, diddy::above(0.0));
    logic.group_by_utime = config.get<bool>("group_by_utime", true);
    logic.traffic = config.get<bool>("traffic", false);
    if (logic.traffic && robot.empty()) {
        throw diddy::ConfigError("config [" + config.section() + "] traffic = true needs the robot's name (robot = \"r1\" "
                                 "in this table, or [host] robot): traffic grants each robot its own DIDDY_TRAFFIC/NAME");
    }
    logic.stale_after_us = config.get<int64_t>("stale_after_ms", 500, diddy::duration_ms()) * 1000;
    logic.max_ahead_us = config.get<int64_t>("max_ahead_ms", 1000, diddy::duration_ms()) * 1000;
    logic.max_behind_us = config.get<int64_t>("max_behind_ms", 10000, diddy::duration_ms()) * 1000;
    settings.stale_check_period_ms = config.get<int64_t>("stale_check_period_ms", 50, diddy::duration_ms());

    // By default its robot's own channels (DIDDY_MEASUREMENT/r1); a value given is taken as written.
    settings.measurement_channel =
        config.get<std::string>("measurement_channel", channel::for_robot(channel::measurement, robot));
    settings.command_channel = config.get<std::string>("command_channel", channel::for_robot(channel::command, robot));
    settings.physical_state_channel =
        config.get<std::string>("physical_state_channel", channel::for_robot(channel::physical_state, robot));
    settings.commit_channel = config.get<std::string>("commit_channel", channel::db_commit);
    settings.whiteboard = config.get_choice("source", "whiteboard", {"whiteboard", "direct"}) == "whiteboard";
    settings.database = config.get<std::string>("database", "diddy-whiteboard.db");
    logic.planning = planning_from_config(config, estimator.start);
    // With a map the planner judges every goal on it: the arena is the map's extent (a Nav2 map's
    // origin is often negative), where the arena_* keys do not say otherwise.
    if (const auto& grid = logic.planning.map) {
        if (!config.contains("arena_min_x")) logic.arena.min_x = grid->origin().x;
        if (!config.contains("arena_min_y")) logic.arena.min_y = grid->origin().y;
        if (!config.contains("arena_max_x")) logic.arena.max_x = grid->far_corner().x;
        if (!config.contains("arena_max_y")) logic.arena.max_y = grid->far_corner().y;
    }
    logic.safety = safety_from_config(config);
    logic.localisation = localisation_from_config(config, logic.planning.max_range_m);
    logic.back_off = back_off_from_config(config, estimator.fused.motor.braking_mps2);
    return settings;
}

}  // namespace diddy::pathfinder
