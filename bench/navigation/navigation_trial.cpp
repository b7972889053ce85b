#include "navigation_trial.hpp"

#include <diddy/movement_power.hpp>
#include "echo_range.hpp"
#include "simulated_robot.hpp"
#include "simulated_ultraborg.hpp"

#include "circle_fit.hpp"
#include "field_bearing.hpp"
#include "magnetometer_calibration.hpp"

#include <diddy/load_names.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace diddy::navigation {

using pathfinder::Reading;

namespace {

// The range component's mount of each simulated module: where the simulator has it, with its model's cone.
range::RangeMount mount_of(const simulator::UltrasonicModule& module, const simulator::RangeModelParameters& model) {
    range::RangeMount mount;
    mount.module = module.socket;
    mount.x_m = module.x_m;
    mount.y_m = module.y_m;
    mount.yaw_deg = module.yaw_deg;
    mount.cone_deg = model.cone_deg;
    mount.min_range_m = model.min_range_m;
    mount.max_range_m = model.max_range_m;
    return mount;
}

}  // namespace

calibration::MagnetometerCalibration calibrate_magnetometer(const simulator::SimulatorSettings& settings) {
    simulator::SimulatedRobot robot(settings);
    std::vector<calibration::PlanePoint> points;
    const int64_t steps = static_cast<int64_t>(std::ceil(370.0 / settings.dynamics.rotation_dps / settings.step_s()));
    for (const simulator::EnginePower power : {simulator::EnginePower{-100, 100}, simulator::EnginePower{100, -100}}) {
        robot.set_power(power);
        for (int64_t step = 0; step < steps; ++step) {
            robot.advance();
            const simulator::StepOutput output = robot.observe(0);
            if (!output.magnetic_fields_ut.empty() && output.magnetic_fields_ut[0]) {
                points.push_back({output.magnetic_fields_ut[0]->x(), output.magnetic_fields_ut[0]->y()});
            }
        }
    }
    const auto fit = calibration::fit_circle(points);
    if (!fit) throw std::runtime_error("the magnetometer calibration's circle fit failed");
    calibration::MagnetometerCalibration result;
    result.offset_ut = {fit->centre_x, fit->centre_y, 0.0};
    return result;
}

TrialResult run_trial(const TrialSettings& settings) {
    if (settings.route.empty()) throw std::invalid_argument("a trial needs a route");
    TrialResult result;
    const calibration::MagnetometerCalibration magnetometer =
        settings.calibrate_magnetometer ? calibrate_magnetometer(settings.simulator) : calibration::MagnetometerCalibration{};
    result.calibration_offset_x = magnetometer.offset_ut[0];
    result.calibration_offset_y = magnetometer.offset_ut[1];

    simulator::SimulatedRobot robot(settings.simulator);
    pathfinder::Pathfinder pathfinder(settings.pathfinder);
    const auto& ultrasonic = settings.simulator.ultrasonic;
    const bool ranges = settings.simulator.world && !ultrasonic.modules.empty();
    const simulator::SimulatedUltraBorg ultraborg(ultrasonic, settings.simulator.step_us(), settings.simulator.seed);
    for (std::size_t i = 0; i < settings.route.size(); ++i) {
        const int action = i == 0 ? pathfinder::route_action::go_to : pathfinder::route_action::append;
        pathfinder.on_command({action, settings.route[i].x, settings.route[i].y, static_cast<int64_t>(i + 1)});
    }
    const int64_t step_us = settings.simulator.step_us();
    const int64_t max_steps = static_cast<int64_t>(settings.max_seconds / settings.simulator.step_s());
    int64_t utime = settings.simulator.start_utime;
    bool route_done = false;
    bool uncertain = false;
    int64_t seq = 0;
    double last_x = 0.0, last_y = 0.0;
    const int64_t shove_utime = settings.shove ? settings.simulator.start_utime + static_cast<int64_t>(settings.shove->at_s * 1e6) : 0;
    bool shoved = false;
    for (int64_t step = 0; step <= max_steps; ++step) {
        if (settings.shove && !shoved && utime >= shove_utime) {
            simulator::RobotState state = robot.state();
            state.pose.x_m += settings.shove->dx_m;
            state.pose.y_m += settings.shove->dy_m;
            robot.restore(state);
            shoved = true;
        }
        const simulator::StepOutput output = robot.observe(utime);
        std::vector<pathfinder::ProcessedGroup> processed;
        const auto feed = [&](const Reading& reading) {
            auto outcome = pathfinder.on_measurement(reading, utime);
            for (auto& group : outcome.processed) processed.push_back(std::move(group));
        };
        if (ranges) {
            // Each echo as the range component makes it a measurement.
            for (const simulator::RangeEcho& echo : ultraborg.fire(output.step_index, output.pose, *settings.simulator.world)) {
                const auto module = std::find_if(ultrasonic.modules.begin(), ultrasonic.modules.end(),
                                                 [&](const auto& m) { return m.socket == echo.socket; });
                const range::RangeMount mount = mount_of(*module, ultrasonic.model);
                const auto converted = range::range_from_echo(echo.echo_us, mount);
                const auto* reading = std::get_if<range::RangeReading>(&converted);
                if (reading == nullptr) continue;
                ++result.range_readings;
                feed({utime, "range-" + std::to_string(echo.socket), ++seq,
                      {{load::range, reading->range_m}, {load::echo, reading->echo ? 1.0 : 0.0}, {load::mount_x, mount.x_m},
                       {load::mount_y, mount.y_m}, {load::mount_yaw, mount.yaw_deg}, {load::cone, mount.cone_deg}}});
            }
        }
        if (!output.magnetic_fields_ut.empty() && output.magnetic_fields_ut[0]) {
            const Eigen::Vector3d& field = *output.magnetic_fields_ut[0];
            // The magnetometer component's conversion; a field it rejects gives no measurement.
            if (const auto bearing = magnetometer::field_bearing_deg(magnetometer, field.x(), field.y())) {
                feed({utime, "magnetometer", ++seq, {{load::bearing, *bearing}}});
            }
        }
        if (output.acceleration_mps2) {
            feed({utime, "accelerometer", ++seq, {{load::x, output.acceleration_mps2->x()}}});
        }
        for (const pathfinder::ProcessedGroup& group : processed) {
            const auto power = diddy::movement_power(static_cast<int8_t>(group.state.movement_state)).value();
            pathfinder.on_engine_power(group.state.utime, {static_cast<double>(power.first), static_cast<double>(power.second)},
                                       group.state.utime);
            robot.set_power({power.first, power.second});
            uncertain = uncertain || group.decision.uncertain;
            if (!group.decision.reached.empty() && !group.state.destination && !route_done) {
                route_done = true;
                result.arrive_s = static_cast<double>(utime - settings.simulator.start_utime) / 1e6;
            }
        }
        {
            const pathfinder::Estimate& estimate = pathfinder.estimate();
            const double error_m = std::hypot(output.pose.x_m - estimate.x, output.pose.y_m - estimate.y);
            result.max_estimate_error_m = std::max(result.max_estimate_error_m, error_m);
            if (shoved && utime >= shove_utime + 10'000'000) {
                result.max_error_after_shove_m = std::max(result.max_error_after_shove_m, error_m);
            }
            if (step > 0) result.driven_m += std::hypot(output.pose.x_m - last_x, output.pose.y_m - last_y);
            last_x = output.pose.x_m;
            last_y = output.pose.y_m;
        }
        if (settings.trajectory_every > 0 && step % settings.trajectory_every == 0) {
            const pathfinder::Estimate& estimate = pathfinder.estimate();
            TrajectoryPoint point;
            point.t_s = static_cast<double>(utime - settings.simulator.start_utime) / 1e6;
            point.true_x = output.pose.x_m;
            point.true_y = output.pose.y_m;
            point.x = estimate.x;
            point.y = estimate.y;
            if (estimate.uncertainty) {
                point.xx = estimate.uncertainty->xx_m2;
                point.xy = estimate.uncertainty->xy_m2;
                point.yy = estimate.uncertainty->yy_m2;
            }
            result.trajectory.push_back(point);
        }
        if (route_done && output.pose.velocity_mps == 0.0) {
            result.finished = true;
            break;
        }
        robot.advance();
        utime += step_us;
    }
    const simulator::Pose& pose = robot.pose();
    const pathfinder::Waypoint& last = settings.route.back();
    result.declared = result.finished && !uncertain;
    result.true_x = pose.x_m;
    result.true_y = pose.y_m;
    result.estimate_x = pathfinder.estimate().x;
    result.estimate_y = pathfinder.estimate().y;
    result.error_x = pose.x_m - last.x;
    result.error_y = pose.y_m - last.y;
    result.error_m = std::hypot(result.error_x, result.error_y);
    const double margin = settings.pathfinder.navigation.destination_margin_m;
    result.within_margin = result.finished && std::abs(result.error_x) <= margin && std::abs(result.error_y) <= margin;
    result.contacts = robot.contacts();
    result.range_fixes = pathfinder.range_fixes();
    return result;
}

}  // namespace diddy::navigation
