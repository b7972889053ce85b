#include "pathfinder.hpp"

#include "text.hpp"

#include <diddy/bearing.hpp>
#include <diddy/clock.hpp>
#include <diddy/log_throttle.hpp>
#include <diddy/movement_power.hpp>

#include <algorithm>
#include <cmath>

namespace diddy::pathfinder {

Pathfinder::Pathfinder(const PathfinderSettings& settings)
    : settings_(settings),
      estimator_(settings.estimator),
      standstill_(settings.standstill),
      grouper_(settings.group_by_utime),
      navigator_(settings.navigation),
      route_(settings.arena, settings.max_route_waypoints),
      history_(settings.max_lateness_us),
      sensor_watch_(settings.stale_after_us),
      motor_(settings.estimator.fused.motor),
      safety_(settings.safety),
      back_off_(settings.back_off) {
    if (settings.planning.map) planner_.emplace(settings.planning);
}

std::optional<std::string> Pathfinder::stamped_far_from_clock(int64_t utime, int64_t now_utime) const {
    if (!utime_in_range(utime)) return std::string("beyond any clock");
    // Before the clock's first tick (sim time) there is nothing more to compare with.
    const int64_t ahead = utime - now_utime;  // both within 2^53 of 0: no overflow
    if (now_utime <= 0 || (ahead <= settings_.max_ahead_us && -ahead <= settings_.max_behind_us)) return std::nullopt;
    const bool future = ahead > 0;
    return number_text(static_cast<double>(future ? ahead : -ahead) / 1e3) +
           (future ? " ms ahead of the clock (max_ahead_ms = " + std::to_string(settings_.max_ahead_us / 1000)
                   : " ms behind the clock (max_behind_ms = " + std::to_string(settings_.max_behind_us / 1000)) +
           ")";
}

MeasurementOutcome Pathfinder::on_measurement(const Reading& reading, int64_t now_utime) {
    MeasurementOutcome outcome;
    if (const auto far = stamped_far_from_clock(reading.utime, now_utime)) {
        outcome.implausible = "measurement from '" + reading.sensor + "' seq " + std::to_string(reading.seq) +
                              " is stamped utime " + std::to_string(reading.utime) + ", " + *far;
        return outcome;
    }
    if (is_range_reading(reading)) return on_range(reading);
    const MeasurementCheck check = check_measurement(reading, settings_.limits);
    if (!check.sample) {
        ++rejected_measurements_;
        outcome.rejection = check.rejection;
        return outcome;
    }
    GroupingOutcome grouped = grouper_.add(*check.sample);
    if (grouped.late) {
        const Placement placement = history_.place(*check.sample);
        if (!placement.replay_from) {
            ++rejected_measurements_;
            if (placement.too_late) ++late_dropped_;
            outcome.rejection = placement.too_late ? placement.rejection : grouped.rejection + ": " + placement.rejection;
            return outcome;
        }
        ++late_used_;
        replay_from(*placement.replay_from);
        outcome.late_used = true;
        sensor_watch_.observe(reading.sensor, *check.sample, now_utime);
        return outcome;
    }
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
    estimator_.forget_timing();
    history_.clear();
    pending_ranges_.clear();
    powers_.clear();
    sensor_watch_.restore({});
    standstill_.restore(std::nullopt);
    turn_watch_.reset();
    // Once is a new run; again and again (thousands of times) is two clocks on one bus: logged
    // the first time and every 1000th.
    if (!worth_logging(++clock_resets_)) return std::nullopt;
    return "the clock went back from utime " + std::to_string(*newest) + " to " + std::to_string(now_utime) +
           " (a simulator started anew, or another run): the pathfinder starts its timing again, keeping its "
           "estimate and its route (" + std::to_string(clock_resets_) + (clock_resets_ == 1 ? " time" : " times") +
           " so far" + (clock_resets_ > 1 ? "; so often: two simulators or two clocks on one bus? diddy-ctl list" : "") + ")";
}

void Pathfinder::estimate_with(const Sample& group, MovementState decided_before, std::vector<TimedRange>& ranges) {
    // The interval since the group before was driven with the power in effect at its start.
    estimator_.apply(group, powers_.in_effect_at(estimator_.last_utime()));
    if (estimator_.kind() == EstimatorKind::dead_reckoning && standstill_.observe(decided_before, group)) {
        estimator_.stand_still();
    }
    for (TimedRange& range : ranges) apply_range(range);
}

bool Pathfinder::localising() const {
    return settings_.localisation.enabled && planner_ && estimator_.kind() == EstimatorKind::fused;
}

void Pathfinder::localise_with(const TimedRange& range) {
    const auto last = estimator_.last_utime();
    if (!last || range.utime > *last) {
        // Applied after the first group at or after its utime. While no group comes (a silent
        // compass), they are kept no longer than a sensor takes to count as silent.
        insert_in_order(pending_ranges_, range);
        const auto stale = std::find_if(pending_ranges_.begin(), pending_ranges_.end(), [&](const TimedRange& r) {
            return r.utime >= pending_ranges_.back().utime - settings_.stale_after_us;
        });
        range_fixes_.too_late += stale - pending_ranges_.begin();
        pending_ranges_.erase(pending_ranges_.begin(), stale);
        return;
    }
    // Its group was processed already (it came after the next sensor sample): filter again from
    // there; or, when it goes last in the newest group, apply it now, which is the same.
    const auto entry = history_.place(range);
    if (!entry) {
        ++range_fixes_.too_late;
        return;
    }
    auto& ranges = history_.entries()[*entry].ranges;
    const bool went_last = !ranges.back().counted && ranges.back().utime == range.utime && ranges.back().sensor == range.sensor;
    if (*entry + 1 == history_.entries().size() && went_last) {
        apply_range(ranges.back());
    } else {
        replay_from(*entry);
    }
}

void Pathfinder::apply_range(TimedRange& range) {
    const bool was_lost = estimator_.lost();
    const auto fix = estimator_.localise(*settings_.planning.map, range.sensor, range.measurement, settings_.localisation);
    if (fix && !range.counted) {
        range_fixes_.count(*fix);
        if (!was_lost && estimator_.lost()) ++range_fixes_.relocalised;
    }
    range.counted = true;
}

void Pathfinder::replay_from(std::size_t entry) {
    auto& entries = history_.entries();
    estimator_ = entries[entry].before;
    standstill_ = entries[entry].standstill_before;
    for (std::size_t i = entry; i < entries.size(); ++i) {
        entries[i].before = estimator_;
        entries[i].standstill_before = standstill_;
        estimate_with(entries[i].group, entries[i].decided_before, entries[i].ranges);
    }
}

ProcessedGroup Pathfinder::process(const Sample& group) {
    const auto after = std::find_if(pending_ranges_.begin(), pending_ranges_.end(),
                                    [&](const TimedRange& r) { return r.utime > group.utime; });
    std::vector<TimedRange> ranges(std::make_move_iterator(pending_ranges_.begin()), std::make_move_iterator(after));
    pending_ranges_.erase(pending_ranges_.begin(), after);
    history_.record({group, last_movement_state_, estimator_, standstill_, std::move(ranges)});
    const std::optional<int64_t> group_before = estimator_.last_utime();
    const CommandedPower power_before = powers_.in_effect_at(group_before);
    estimate_with(group, last_movement_state_, history_.entries().back().ranges);
    ProcessedGroup result;
    // Only the pathfinder's own turns in place count: not a calibration's, which drives the
    // motors itself with the robot component stopped.
    const bool turning = last_movement_state_ == MovementState::rotate_left || last_movement_state_ == MovementState::rotate_right;
    const double model_rate_dps = turning && group_before ? motor_.targets(power_before).turn_rate_dps : 0.0;
    const double dt_s = group_before ? static_cast<double>(group.utime - *group_before) / 1e6 : 0.0;
    if (auto given_up = turn_watch_.observe(model_rate_dps, dt_s, group.bearing_deg)) {
        turn_problem_ = *given_up;
        result.turn_given_up = *given_up;
        route_ = Route(settings_.arena, settings_.max_route_waypoints);
        cancelled_move_ = move_;  // under traffic: its grants would only give the route back
    }
    // The history filters again from its oldest entry at most, with the power in effect where
    // that entry's interval starts: older powers are of no interval still to predict.
    if (const auto from = history_.entries().front().before.last_utime()) powers_.forget_before(*from);
    result.previous_movement_state = last_movement_state_;
    back_off_.track(last_movement_state_, estimator_.estimate());
    result.decision = navigator_.decide(estimator_.estimate(), route_, last_movement_state_);
    apply_safety(group.utime, result);
    last_movement_state_ = result.decision.movement_state;
    if (const auto expected = movement_power(static_cast<int8_t>(last_movement_state_))) {
        powers_.expect(group.utime, {expected->first * power_scale_, expected->second * power_scale_});
    }
    // A goal reached claims its arrival; a planner's corner on the way does not.
    const auto& reached = result.decision.reached;
    const auto goal = std::find_if(reached.rbegin(), reached.rend(), [](const Waypoint& w) { return !w.via; });
    if (goal != reached.rend()) {
        arrival_ = ArrivalClaim{goal->request_id, !result.decision.uncertain,
                                result.decision.uncertain ? navigator_.why_uncertain(estimator_.estimate()) : ""};
    }
    result.state.utime = group.utime;
    result.state.estimate = estimator_.estimate();
    result.state.movement_state = result.decision.movement_state;
    result.state.destination = route_.destination();
    result.state.arrival = arrival_;
    return result;
}

MovementState Pathfinder::halt() const {
    return navigator_.moving(estimator_.estimate()) ? MovementState::breaking : MovementState::stopped;
}

void Pathfinder::apply_safety(int64_t utime, ProcessedGroup& result) {
    const Estimate& now = estimator_.estimate();
    MovementState& decided = result.decision.movement_state;
    if (back_off_.active()) {
        const BackOffStep step =
            back_off_.step(now, safety_.nearest_ahead(utime), safety_.why_stop_reversing(utime), utime);
        if (step.reversing) {
            decided = MovementState::reverse;
            result.safety_stop = safety_stop_;  // still the back-off's own words
            return;
        }
        decided = halt();
        result.backed_off = step.message;
        const std::string why = replan_pending_.value_or("stopped short") + "; backed off to (" + number_text(now.x) +
                                ", " + number_text(now.y) + ")";
        replan_pending_.reset();
        if (!route_.waypoints().empty()) result.route_change = plan_again(why);
        return;
    }
    stop_short(utime, result);
    if (replan_pending_ && !back_off_.active()) {
        // Too near what the sensors saw to plan from: brake, and standing, back off it first.
        if (navigator_.moving(now)) {
            decided = MovementState::breaking;
            return;
        }
        if (route_.destination() && begin_back_off(utime, result, *replan_pending_)) return;
        // No back-off came of it: plan from here (its way out first), or say boxed in.
        const std::string why = *replan_pending_;
        replan_pending_.reset();
        if (route_.waypoints().empty()) return;  // the route went meanwhile (a cancel): nothing to plan
        result.route_change = plan_again(why);
        if (!route_.destination()) decided = halt();
    }
}

void Pathfinder::stop_short(int64_t utime, ProcessedGroup& result) {
    const Estimate& now = estimator_.estimate();
    MovementState& decided = result.decision.movement_state;
    if (!route_.destination()) return;
    std::optional<std::string> why;
    if (decided == MovementState::forward) {
        why = safety_.why_stop(utime, std::hypot(route_.destination()->x - now.x, route_.destination()->y - now.y));
    } else if (planner_ && (decided == MovementState::rotate_left || decided == MovementState::rotate_right)) {
        why = safety_.why_stop_turning(utime, planner_->costmap().footprint().turning_reach_m());
    }
    if (!why) return;
    decided = halt();
    result.safety_stop = safety_stop_ = "stopped short: " + *why;
    // Standing, too near to turn clear, on a route the planner can change: back off first.
    if (decided == MovementState::stopped) begin_back_off(utime, result, safety_stop_);
}

bool Pathfinder::begin_back_off(int64_t utime, ProcessedGroup& result, const std::string& why) {
    if (!planner_ || settings_.traffic) return false;
    const auto ahead = safety_.nearest_ahead(utime);
    if (!ahead) return false;
    const BackOffStep step = back_off_.begin(*ahead, estimator_.estimate(), *route_.destination(), utime);
    if (step.reversing) {
        result.decision.movement_state = MovementState::reverse;
        result.safety_stop = safety_stop_ = step.message;
        return true;
    }
    if (!step.message.empty()) result.safety_stop = safety_stop_ = why + "; " + step.message;
    return false;
}

std::optional<std::string> Pathfinder::on_engine_power(int64_t utime, const CommandedPower& power, int64_t now_utime) {
    const auto percent = [](double side) { return std::isfinite(side) && std::abs(side) <= 100.0; };
    if (!percent(power.left_percent) || !percent(power.right_percent)) {
        return "engine power (" + number_text(power.left_percent) + ", " + number_text(power.right_percent) +
               ") % at utime " + std::to_string(utime) + ": a side beyond +-100 %";
    }
    if (const auto far = stamped_far_from_clock(utime, now_utime)) return "engine power at utime " + std::to_string(utime) + " " + *far;
    const double magnitude = std::max(std::abs(power.left_percent), std::abs(power.right_percent));
    if (magnitude > 0.0) power_scale_ = magnitude / 100.0;
    if (!powers_.record(utime, power)) return std::nullopt;
    if (const auto from = history_.first_driven_from(utime)) replay_from(*from);
    return std::nullopt;
}

CommandAnswer Pathfinder::on_command(const RouteCommand& command) {
    if (auto earlier = answered_.find(command.request_id)) {
        CommandAnswer repeated;
        repeated.outcome = *earlier;
        repeated.repeated = true;
        return repeated;
    }
    if (settings_.traffic) {
        CommandAnswer answer;
        if (command.action == route_action::cancel) {
            cancelled_move_ = move_;
            route_ = Route(settings_.arena, settings_.max_route_waypoints);
            answer.outcome = {true, "CANCEL: stopped; the traffic component's grants for move " + std::to_string(move_) +
                                        " are ignored until it sends another move"};
        } else {
            answer.outcome = {false, "refused: this robot is driven by a traffic component (traffic = true): send it "
                                     "with diddy-ctl --robot NAME move PLACE (or X Y)"};
        }
        answered_.remember(command.request_id, answer.outcome);
        return answer;
    }
    const bool planning = planner_ && (command.action == route_action::go_to || command.action == route_action::append) &&
                          std::isfinite(command.x) && std::isfinite(command.y);
    CommandAnswer answer;
    if (planning) {
        answer = planned_command(command);
    } else {
        answer.outcome = route_.apply(command);
    }
    answered_.remember(command.request_id, answer.outcome);
    if (answer.outcome.accepted) {
        turn_problem_.clear();  // a new route: its turns are judged anew
        turn_watch_.reset();
        route_problem_.clear();
    }
    return answer;
}

bool Pathfinder::on_grant(const TrafficGrant& grant) {
    if (grant.move_id != 0 && grant.move_id == cancelled_move_) return false;
    // The same grant again (traffic sends each once a second): the route driven from it stands,
    // also once its points are reached and dropped.
    if (last_grant_ && *last_grant_ == grant) return false;
    // The goal of a move it has claimed the arrival for: traffic's grant after the arrival,
    // which would only send it to the goal again.
    if (grant.to_goal && grant.move_id != 0 && arrival_ && arrival_->request_id == grant.move_id) return false;
    last_grant_ = grant;
    std::vector<Waypoint> route;
    for (std::size_t i = 0; i < grant.points.size(); ++i) {
        const bool last = i + 1 == grant.points.size();
        const auto [x, y] = grant.points[i];
        // Where the lane turns the robot turns on the spot, so it must be there, not 0.15 m short:
        // in a 0.5 m aisle the diagonal from there would cut the shelf's corner. The way into the
        // first point is the estimate's, a few centimetres off the lane: only a turn of over 45
        // degrees there is a corner (the warehouse's are 59 degrees and more), or a point passed
        // beside by more than the aim would be turned back for.
        bool corner = false;
        if (!last) {
            const auto [from_x, from_y] = i == 0 ? std::pair{estimate().x, estimate().y} : grant.points[i - 1];
            const auto [to_x, to_y] = grant.points[i + 1];
            const double least_deg = i == 0 ? 45.0 : 10.0;
            corner = std::hypot(x - from_x, y - from_y) > 1e-6 && turn_at_deg(from_x, from_y, x, y, to_x, to_y) > least_deg;
        }
        // Only the stop line is stopped at; the goal's arrival is claimed for the move.
        route.push_back({x, y, last && grant.to_goal ? grant.move_id : 0, !last, corner});
    }
    if (grant.move_id != move_) {
        move_ = grant.move_id;
        cancelled_move_ = 0;
        turn_problem_.clear();
        turn_watch_.reset();
    }
    if (std::equal(route.begin(), route.end(), route_.waypoints().begin(), route_.waypoints().end())) return false;
    replace_route(route);
    return true;
}

namespace {

CommandAnswer refused_answer(std::string why) {
    CommandAnswer answer;
    answer.outcome = {false, std::move(why)};
    return answer;
}

}  // namespace

CommandAnswer Pathfinder::planned_command(const RouteCommand& command) {
    const bool go_to = command.action == route_action::go_to;
    const std::string action = go_to ? "GOTO" : "APPEND";
    const std::string goal = "(" + number_text(command.x) + ", " + number_text(command.y) + ")";
    const auto& queued = route_.waypoints();
    const std::string kept = "; route kept (" + std::to_string(queued.size()) +
                             (queued.size() == 1 ? " waypoint)" : " waypoints)");
    map::WorldPoint from{estimate().x, estimate().y};
    if (!go_to && !queued.empty()) from = {queued.back().x, queued.back().y};
    auto planned = planner_->plan(from, {command.x, command.y, command.request_id});
    if (auto* why = std::get_if<std::string>(&planned)) {
        return refused_answer("refused " + action + " " + goal + ": " + *why + kept);
    }
    auto& waypoints = std::get<std::vector<Waypoint>>(planned);
    if (!go_to && queued.size() + waypoints.size() > settings_.max_route_waypoints) {
        return refused_answer("refused APPEND " + goal + ": its route of " + std::to_string(waypoints.size()) +
                              " waypoints does not fit in the route (max_route_waypoints " +
                              std::to_string(settings_.max_route_waypoints) + ")" + kept);
    }
    std::vector<Waypoint> route = go_to ? std::vector<Waypoint>{} : std::vector<Waypoint>(queued.begin(), queued.end());
    route.insert(route.end(), waypoints.begin(), waypoints.end());
    replace_route(route);
    CommandAnswer answer;
    answer.planned.push_back(from);
    double length = 0.0;
    for (const Waypoint& waypoint : waypoints) {
        length += std::hypot(waypoint.x - answer.planned.back().x, waypoint.y - answer.planned.back().y);
        answer.planned.push_back({waypoint.x, waypoint.y});
    }
    answer.outcome = {true, action + " " + goal + " accepted: planned " + number_text(std::round(length * 100) / 100) +
                                " m, " + std::to_string(waypoints.size()) +
                                (waypoints.size() == 1 ? " waypoint" : " waypoints") + ", on " + settings_.planning.map_file};
    return answer;
}

void Pathfinder::replace_route(const std::vector<Waypoint>& waypoints) {
    route_ = Route(settings_.arena, settings_.max_route_waypoints);
    for (const Waypoint& waypoint : waypoints) {
        route_.apply({route_action::append, waypoint.x, waypoint.y, waypoint.request_id, waypoint.via, waypoint.corner});
    }
}

MeasurementOutcome Pathfinder::on_range(const Reading& reading) {
    MeasurementOutcome outcome;
    auto parsed = range_measurement(reading);
    if (auto* why = std::get_if<std::string>(&parsed)) {
        ++rejected_measurements_;
        outcome.rejection = *why;
        return outcome;
    }
    const RangeMeasurement& measurement = std::get<RangeMeasurement>(parsed);
    safety_.observe(reading.sensor, reading.utime, measurement);
    if (localising()) localise_with({reading.utime, reading.sensor, measurement});
    if (!planner_) return outcome;  // no map to mark: the safety layer alone uses it
    outcome.costmap_changed = planner_->observe(measurement, estimate());
    // Under traffic the route is the grant: the traffic component, not the costmap, routes.
    if (outcome.costmap_changed && !settings_.traffic) outcome.route_change = replan_if_blocked();
    return outcome;
}

std::optional<RouteChange> Pathfinder::replan_if_blocked() {
    const map::WorldPoint here{estimate().x, estimate().y};
    const auto blocked = planner_->blocked(here, route_.waypoints());
    if (!blocked) return std::nullopt;
    if (planner_->costmap().lethal_at(here) && settings_.back_off.back_off_m > 0.0) {
        // Too near what it saw to plan from: the safety layer backs the robot off first (when
        // the echo is ahead; else the next group plans its way out from here, or finds it
        // boxed in).
        replan_pending_ = "the route was blocked at (" + number_text(blocked->where.x) + ", " +
                          number_text(blocked->where.y) + "), too near the robot to plan from";
        return std::nullopt;
    }
    return plan_again("the route was blocked at (" + number_text(blocked->where.x) + ", " +
                      number_text(blocked->where.y) + ")");
}

RouteChange Pathfinder::plan_again(const std::string& why) {
    const map::WorldPoint here{estimate().x, estimate().y};
    std::vector<Waypoint> goals;
    for (const Waypoint& waypoint : route_.waypoints()) {
        if (!waypoint.via) goals.push_back(waypoint);
    }
    std::vector<Waypoint> route;
    map::WorldPoint from = here;
    for (const Waypoint& goal : goals) {
        auto planned = planner_->plan(from, goal);
        if (auto* refusal = std::get_if<std::string>(&planned)) {
            route_ = Route(settings_.arena, settings_.max_route_waypoints);  // stop: nothing is left to drive to
            route_problem_ = "boxed in: " + why + " and no other route reaches (" +
                             number_text(goal.x) + ", " + number_text(goal.y) + "): " + *refusal +
                             "; stopped and dropped the route: clear the way and send the goal again";
            return RouteChange{true, route_problem_};
        }
        const auto& part = std::get<std::vector<Waypoint>>(planned);
        route.insert(route.end(), part.begin(), part.end());
        from = {goal.x, goal.y};
    }
    replace_route(route);
    ++replans_;
    return RouteChange{false, why + ": planned again, " + std::to_string(route.size()) +
                                  (route.size() == 1 ? " waypoint" : " waypoints") + " (" + std::to_string(replans_) +
                                  (replans_ == 1 ? " replan" : " replans") + " so far)"};
}

PhysicalState Pathfinder::stopped_state(int64_t utime) const {
    PhysicalState state;
    state.utime = utime;
    state.estimate = estimator_.estimate();
    state.movement_state = MovementState::stopped;
    state.destination = route_.destination();
    state.arrival = arrival_;
    return state;
}

SavedState Pathfinder::save() const {
    SavedState saved;
    saved.estimate = estimator_.estimate();
    if (const FusedEstimator* fused = estimator_.fused()) saved.filter = fused->save();
    if (const auto last = grouper_.last_ready_utime()) saved.power_in_effect = {*last, powers_.in_effect_at(last)};
    saved.power_scale = power_scale_;
    saved.late_samples_used = late_used_;
    saved.late_samples_dropped = late_dropped_;
    saved.last_group_utime = grouper_.last_ready_utime();
    saved.waiting_groups = grouper_.waiting();
    saved.route.assign(route_.waypoints().begin(), route_.waypoints().end());
    saved.sensors = sensor_watch_.state();
    saved.rejected_measurements = rejected_measurements_;
    saved.movement_state = last_movement_state_;
    saved.quiet_since_utime = standstill_.quiet_since_utime();
    saved.arrival = arrival_;
    return saved;
}

std::vector<std::string> Pathfinder::restore(const SavedState& saved) {
    if (saved.filter && estimator_.fused()) {
        estimator_.restore(*saved.filter, saved.last_group_utime);
    } else {
        estimator_.restore(saved.estimate, saved.last_group_utime);  // from dead reckoning, or an older state
    }
    powers_.clear();
    if (saved.power_in_effect) powers_.record(saved.power_in_effect->first, saved.power_in_effect->second);
    power_scale_ = saved.power_scale;
    late_used_ = saved.late_samples_used;
    late_dropped_ = saved.late_samples_dropped;
    grouper_.restore(saved.last_group_utime, saved.waiting_groups);
    sensor_watch_.restore(saved.sensors);
    rejected_measurements_ = saved.rejected_measurements;
    last_movement_state_ = saved.movement_state;
    standstill_.restore(saved.quiet_since_utime);
    arrival_ = saved.arrival;

    std::vector<std::string> warnings;
    route_ = Route(settings_.arena, settings_.max_route_waypoints);
    for (const Waypoint& waypoint : saved.route) {
        const CommandOutcome outcome =
            route_.apply({route_action::append, waypoint.x, waypoint.y, waypoint.request_id, waypoint.via, waypoint.corner});
        if (!outcome.accepted) {
            warnings.push_back("saved waypoint dropped: " + outcome.message);
        }
    }
    return warnings;
}

}  // namespace diddy::pathfinder
