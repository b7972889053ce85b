#pragma once
// The pathfinder without the bus (the thesis's Finder block): measurements in, physical
// states out, commands edit the route. pathfinder_component.cpp only moves messages.
//
//   Reading -> check_measurement -> MeasurementGrouper -> Estimator -> Navigator -> PhysicalState
//   RouteCommand -> Route                                                ^ reads and pops the route
//   EnginePower -> PowerLog -> the fused estimator's motor model
//   a late sample -> EstimateHistory: into its group, and the estimator filters again from there
//   SensorWatch: is every input of the estimate still coming?
//   Standstill: engines off and nothing measured for a while: the robot stands (velocity 0).
//   TurnWatch: does the compass follow the turns the motor model predicts? If not, stop.
//   With a map: range readings correct the fused estimate against it (map_localisation.hpp).
//   RoutePlanner plans each goal's route on the costmap; range readings mark and clear it, and a
//   route they block is planned again. SafetyStop: never forward into an echo.
//   BackOff: stopped short too near to turn, reverse a little, then plan again.

#include "answered_commands.hpp"
#include "back_off.hpp"
#include "estimate_history.hpp"
#include "estimator.hpp"
#include "measurement.hpp"
#include "measurement_grouper.hpp"
#include "movement_state.hpp"
#include "navigator.hpp"
#include "power_log.hpp"
#include "reading.hpp"
#include "route.hpp"
#include "route_planner.hpp"
#include "safety_stop.hpp"
#include "saved_state.hpp"
#include "sensor_watch.hpp"
#include "standstill.hpp"
#include "turn_watch.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace diddy::pathfinder {

struct PathfinderSettings {
    EstimatorSettings estimator;
    NavigationSettings navigation;
    StandstillSettings standstill;
    MeasurementLimits limits;
    Arena arena;
    std::size_t max_route_waypoints = 1000;
    bool group_by_utime = true;
    int64_t stale_after_us = 500'000;
    // A measurement stamped further ahead of the clock than this cannot have been taken yet:
    // refused, so that it cannot make every real measurement look old. One stamped further
    // behind is not of this run (or is forged): refused, so that dead reckoning never
    // integrates over the gap between it and the real ones.
    int64_t max_ahead_us = 1'000'000;
    int64_t max_behind_us = 10'000'000;
    // A sample up to this much older than the newest processed group is still used (the
    // estimator filters again from its group); 0 refuses every late one, as the thesis did.
    int64_t max_lateness_us = 250'000;
    PlanningSettings planning;  // without a map: no planning, the goals are driven to in straight lines
    SafetySettings safety;
    MapLocalisationSettings localisation;  // only with a map and the fused estimator
    BackOffSettings back_off;  // only with a map: a back-off ends with the route planned again
    // Driven by a traffic component (traffic = true): the route is its grant, nothing else; no
    // goal is taken from DIDDY_COMMAND, nothing is planned, and the safety layer stops the robot
    // but never backs it off (against a one-way lane, into a robot behind).
    bool traffic = false;
};

// What DIDDY_PHYSICAL_STATE carries.
struct PhysicalState {
    int64_t utime = 0;  // the newest sample it was computed from (or the clock, when stopped as stale)
    Estimate estimate;
    MovementState movement_state = MovementState::stopped;
    std::optional<Waypoint> destination;
    std::optional<ArrivalClaim> arrival;  // of the last waypoint reached; none reached since it started
};

// What a range reading or a back-off did to the route (with a map): planned again around what it showed,
// or no route is left (the robot is boxed in: it stops, the route is dropped).
struct RouteChange {
    bool blocked = false;
    std::string message;  // what happened and, when blocked, what to do
};

struct ProcessedGroup {
    PhysicalState state;
    NavigationDecision decision;
    MovementState previous_movement_state = MovementState::stopped;  // what the group before decided
    std::string turn_given_up;  // set on the group where the compass was found not to follow a turn
    std::string safety_stop;    // set while the safety layer holds the robot or backs it off: why
    std::string backed_off;     // set on the group where a back-off ended: how far, why it ended
    std::optional<RouteChange> route_change;  // the route planned again after a back-off
};

struct MeasurementOutcome {
    std::string rejection;                  // set when the measurement was refused as unusable
    std::string implausible;                // set when it was refused as impossible (stamped far from the clock)
    std::vector<ProcessedGroup> processed;  // oldest first; often none (waiting for the other half)
    bool sensors_back = false;              // this measurement ended a silence
    bool late_used = false;                 // it came late, and the estimate was filtered again with it
    bool costmap_changed = false;           // a range reading marked or cleared a cell
    std::optional<RouteChange> route_change;  // and the route was planned again, or given up
};

struct CommandAnswer {
    CommandOutcome outcome;
    bool repeated = false;  // a resend of a command already answered: nothing changed
    // With a map, for a GOTO or APPEND taken: the route planned, from where it starts (the
    // estimate, or the last waypoint queued before an APPEND) to the goal.
    std::vector<map::WorldPoint> planned;
};

class Pathfinder {
public:
    explicit Pathfinder(const PathfinderSettings& settings);

    // now_utime: the clock now, for the plausibility and silence checks only; the estimate
    // uses sample time.
    MeasurementOutcome on_measurement(const Reading& reading, int64_t now_utime);
    CommandAnswer on_command(const RouteCommand& command);
    // A traffic component's grant (traffic = true): the route becomes its points, driven through
    // and stopped at the last; the arrival is claimed for the move only at its goal. Returns
    // whether the route changed. A grant of a move cancelled here is ignored.
    bool on_grant(const TrafficGrant& grant);
    // What the robot drives with from `utime` (that of the physical state it answered) on.
    // Until it arrives, the pathfinder expects the power of the state it decided, at the scale
    // the robot last drove with (power_percent, a power limit): in lockstep the simulator may
    // step before this message reaches the pathfinder, and the estimate must not depend on
    // which came first. A power other than the expected one filters again from there.
    // Returns why it was refused when it cannot be the robot's: a side beyond +-100 %, or stamped
    // further from the clock than max_ahead_us / max_behind_us (as a measurement would be).
    std::optional<std::string> on_engine_power(int64_t utime, const CommandedPower& power, int64_t now_utime);

    // The periodic silence check.
    SensorWatch::Change check_sensors(int64_t now_utime) { return sensor_watch_.check(now_utime); }
    // When the clock went back past the times this pathfinder has seen (a simulator started
    // anew, another run): forgets them (grouping, integration, freshness; the estimate and the
    // route stay) and says so, the first time and every 1000th (diddy/log_throttle.hpp);
    // otherwise nothing. Called before each measurement and check.
    std::optional<std::string> follow_clock(int64_t now_utime);
    uint64_t clock_resets() const { return clock_resets_; }
    bool sensors_stale() const { return sensor_watch_.stale(); }
    std::vector<Silence> silences(int64_t now_utime) const { return sensor_watch_.silences(now_utime); }
    // The estimate, told to stop (published while a sensor is silent).
    PhysicalState stopped_state(int64_t utime) const;

    const Estimate& estimate() const { return estimator_.estimate(); }
    const Route& route() const { return route_; }
    const std::optional<ArrivalClaim>& arrival() const { return arrival_; }
    int64_t rejected_measurements() const { return rejected_measurements_; }
    int64_t late_samples_used() const { return late_used_; }
    int64_t late_samples_dropped() const { return late_dropped_; }
    EstimatorKind estimator_kind() const { return estimator_.kind(); }
    const Estimator& estimator() const { return estimator_; }
    const PathfinderSettings& settings() const { return settings_; }
    // Why the last turn was given up (TurnWatch), until the next accepted command; "" otherwise.
    const std::string& turn_problem() const { return turn_problem_; }
    // Why the route was given up (boxed in), until the next accepted command; "" otherwise.
    const std::string& route_problem() const { return route_problem_; }
    // The planner, with a map: its costmap for DIDDY_COSTMAP.
    const RoutePlanner* planner() const { return planner_ ? &*planner_ : nullptr; }
    int64_t replans() const { return replans_; }
    // What localisation against the map made of the range readings (all zero when not localising).
    const RangeFixCounts& range_fixes() const { return range_fixes_; }

    SavedState save() const;
    // Continues from a saved state; returns a warning for every waypoint the arena now refuses.
    std::vector<std::string> restore(const SavedState& saved);

private:
    ProcessedGroup process(const Sample& group);
    MeasurementOutcome on_range(const Reading& reading);
    // GOTO or APPEND with a map: the route planned to the goal, or the refusal.
    CommandAnswer planned_command(const RouteCommand& command);
    // The route planned again from the estimate through its goals, when the costmap now blocks it.
    std::optional<RouteChange> replan_if_blocked();
    // The route planned again from the estimate through its goals; `why` begins its message.
    RouteChange plan_again(const std::string& why);
    // The safety layer on the navigator's decision: stop short of an echo ahead, back off.
    void apply_safety(int64_t utime, ProcessedGroup& result);
    // Engines off: BREAKING while the estimate moves (either way), else STOPPED.
    MovementState halt() const;
    // Stops a FORWARD short of an echo ahead, and a turn in place (with a map) whose corners
    // would reach one; standing, it backs off.
    void stop_short(int64_t utime, ProcessedGroup& result);
    // With a map, a standing robot and an echo ahead nearer than back_off_clear_m: REVERSE.
    // Or not, and `why` the safety layer holds it, with the reason it cannot back off.
    bool begin_back_off(int64_t utime, ProcessedGroup& result, const std::string& why);
    void replace_route(const std::vector<Waypoint>& waypoints);
    // Why `utime` cannot be of this run by the clock (beyond any clock, too far ahead or behind).
    std::optional<std::string> stamped_far_from_clock(int64_t utime, int64_t now_utime) const;
    // The estimator's step for one group, in time or again from a late sample.
    void estimate_with(const Sample& group, MovementState decided_before, std::vector<TimedRange>& ranges);
    // With a map and the fused estimator (and [pathfinder] localise): range readings correct the estimate.
    bool localising() const;
    // A range reading for the estimate: kept for the first group at or after it, or placed into
    // its group in the history and filtered again from there.
    void localise_with(const TimedRange& range);
    // One reading against the map, counted the first time only.
    void apply_range(TimedRange& range);
    void replay_from(std::size_t entry);

    PathfinderSettings settings_;
    Estimator estimator_;
    Standstill standstill_;
    MeasurementGrouper grouper_;
    Navigator navigator_;
    Route route_;
    PowerLog powers_;
    EstimateHistory history_;
    SensorWatch sensor_watch_;
    AnsweredCommands answered_;
    MotorModel motor_;  // the turn rate the TurnWatch holds the compass to (the fused estimator's model)
    TurnWatch turn_watch_;
    std::string turn_problem_;
    uint64_t clock_resets_ = 0;
    int64_t rejected_measurements_ = 0;
    int64_t cancelled_move_ = 0;  // traffic: the move a CANCEL stopped, whose grants are ignored
    int64_t move_ = 0;            // traffic: the move of the grant driven
    std::optional<TrafficGrant> last_grant_;
    double power_scale_ = 1.0;  // the robot's last nonzero power over the movement state's
    int64_t late_used_ = 0;
    int64_t late_dropped_ = 0;
    MovementState last_movement_state_ = MovementState::stopped;  // what the navigator decided last
    std::optional<ArrivalClaim> arrival_;  // of the last waypoint reached
    std::optional<RoutePlanner> planner_;  // with a map
    SafetyStop safety_;
    BackOff back_off_;
    std::string safety_stop_;  // the safety layer's words while it holds or backs the robot
    // A range reading blocked the route where the robot stands, too near to plan from: why;
    // planned again after the back-off (or at the next group, when none comes of it).
    std::optional<std::string> replan_pending_;
    std::string route_problem_;
    int64_t replans_ = 0;
    std::vector<TimedRange> pending_ranges_;  // in applied_before order, for the next groups
    RangeFixCounts range_fixes_;
};

}  // namespace diddy::pathfinder
