#include "pathfinder.hpp"

#include "text.hpp"

#include <diddy/clock.hpp>

#include <algorithm>

namespace diddy::pathfinder {

Pathfinder::Pathfinder(const PathfinderSettings& settings)
    : settings_(settings),
      estimator_(settings.estimator),
      standstill_(settings.standstill),
      grouper_(settings.group_by_utime),
      navigator_(settings.navigation),
      route_(settings.arena, settings.max_route_waypoints),
      sensor_watch_(settings.stale_after_us) {}

MeasurementOutcome Pathfinder::on_measurement(const Reading& reading, int64_t now_utime) {
    MeasurementOutcome outcome;
    if (!utime_in_range(reading.utime)) {
        outcome.implausible = "measurement from '" + reading.sensor + "' seq " + std::to_string(reading.seq) +
                              " is stamped utime " + std::to_string(reading.utime) + ", beyond any clock";
        return outcome;
    }
    // Before the clock's first tick (sim time) there is nothing more to compare with.
    const int64_t ahead = reading.utime - now_utime;  // both within 2^53 of 0: no overflow
    if (now_utime > 0 && (ahead > settings_.max_ahead_us || -ahead > settings_.max_behind_us)) {
        const bool future = ahead > 0;
        outcome.implausible = "measurement from '" + reading.sensor + "' seq " + std::to_string(reading.seq) +
                              " is stamped utime " + std::to_string(reading.utime) + ", " +
                              number_text(static_cast<double>(future ? ahead : -ahead) / 1e3) +
                              (future ? " ms ahead of the clock (max_ahead_ms = " + std::to_string(settings_.max_ahead_us / 1000)
                                      : " ms behind the clock (max_behind_ms = " + std::to_string(settings_.max_behind_us / 1000)) +
                              ")";
        return outcome;
    }
    const MeasurementCheck check = check_measurement(reading, settings_.limits);
    if (!check.sample) {
        ++rejected_measurements_;
        outcome.rejection = check.rejection;
        return outcome;
    }
    GroupingOutcome grouped = grouper_.add(*check.sample);
    if (!grouped.rejection.empty()) {
        ++rejected_measurements_;
        outcome.rejection = grouped.rejection;
        return outcome;
    }
    outcome.sensors_back =
        sensor_watch_.observe(reading.sensor, *check.sample, now_utime) == SensorWatch::Change::became_fresh;
    for (const Sample& group : grouped.ready) {
        outcome.processed.push_back(process(group));
    }
    return outcome;
}

std::optional<std::string> Pathfinder::follow_clock(int64_t now_utime) {
    std::optional<int64_t> newest = grouper_.last_ready_utime();
    if (!grouper_.waiting().empty()) newest = std::max(newest.value_or(INT64_MIN), grouper_.waiting().back().utime);
    for (const auto& input : {sensor_watch_.state().bearing, sensor_watch_.state().acceleration}) {
        if (input.newest_utime) newest = std::max(newest.value_or(INT64_MIN), *input.newest_utime);
    }
    if (now_utime <= 0 || !newest || *newest <= now_utime + settings_.max_ahead_us) {
        return std::nullopt;
    }
    grouper_.restore(std::nullopt, {});
    estimator_.restore(estimator_.estimate(), std::nullopt);
    sensor_watch_.restore({});
    standstill_.restore(std::nullopt);
    return "the clock went back from utime " + std::to_string(*newest) + " to " + std::to_string(now_utime) +
           " (a simulator started anew, or another run): the pathfinder starts its timing again, keeping its "
           "estimate and its route";
}

ProcessedGroup Pathfinder::process(const Sample& group) {
    estimator_.apply(group);
    if (standstill_.observe(last_movement_state_, group)) estimator_.stand_still();
    ProcessedGroup result;
    result.previous_movement_state = last_movement_state_;
    result.decision = navigator_.decide(estimator_.estimate(), route_, last_movement_state_);
    last_movement_state_ = result.decision.movement_state;
    result.state.utime = group.utime;
    result.state.estimate = estimator_.estimate();
    result.state.movement_state = result.decision.movement_state;
    result.state.destination = route_.destination();
    return result;
}

CommandAnswer Pathfinder::on_command(const RouteCommand& command) {
    if (auto earlier = answered_.find(command.request_id)) {
        return {*earlier, true};
    }
    CommandOutcome outcome = route_.apply(command);
    answered_.remember(command.request_id, outcome);
    return {outcome, false};
}

PhysicalState Pathfinder::stopped_state(int64_t utime) const {
    PhysicalState state;
    state.utime = utime;
    state.estimate = estimator_.estimate();
    state.movement_state = MovementState::stopped;
    state.destination = route_.destination();
    return state;
}

SavedState Pathfinder::save() const {
    SavedState saved;
    saved.estimate = estimator_.estimate();
    saved.last_group_utime = grouper_.last_ready_utime();
    saved.waiting_groups = grouper_.waiting();
    saved.route.assign(route_.waypoints().begin(), route_.waypoints().end());
    saved.sensors = sensor_watch_.state();
    saved.rejected_measurements = rejected_measurements_;
    saved.movement_state = last_movement_state_;
    saved.quiet_since_utime = standstill_.quiet_since_utime();
    return saved;
}

std::vector<std::string> Pathfinder::restore(const SavedState& saved) {
    estimator_.restore(saved.estimate, saved.last_group_utime);
    grouper_.restore(saved.last_group_utime, saved.waiting_groups);
    sensor_watch_.restore(saved.sensors);
    rejected_measurements_ = saved.rejected_measurements;
    last_movement_state_ = saved.movement_state;
    standstill_.restore(saved.quiet_since_utime);

    std::vector<std::string> warnings;
    route_ = Route(settings_.arena, settings_.max_route_waypoints);
    for (const Waypoint& waypoint : saved.route) {
        const CommandOutcome outcome = route_.apply({route_action::append, waypoint.x, waypoint.y});
        if (!outcome.accepted) {
            warnings.push_back("saved waypoint dropped: " + outcome.message);
        }
    }
    return warnings;
}

}  // namespace diddy::pathfinder
