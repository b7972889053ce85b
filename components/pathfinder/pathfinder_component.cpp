// pathfinder: estimates where the robot is from its sensors and decides how it moves to
// the next waypoint (the thesis's PathFinder module: PhysicalStateHandler, CommandHandler
// and PathHandler). The logic lives in pathfinder_logic (pathfinder.hpp, whiteboard_source.hpp);
// the settings in pathfinder_config.cpp; this file only moves messages between the bus and them.
//
//   DIDDY_DB_COMMIT (db_commit_t) -> rows of the whiteboard --+
//   or DIDDY_MEASUREMENT (measurement_t) ---------------------+-> estimate + decision -> DIDDY_PHYSICAL_STATE
//   DIDDY_COMMAND (command_t) -> route -> DIDDY_COMMAND_REPLY (command_reply_t): accepted, or why not
//   DIDDY_ENGINE_POWER (engine_power_t) -> the fused estimator's motor model
//   with a map: range measurements -> costmap -> the route planned again -> DIDDY_ROUTE, DIDDY_COSTMAP
//
// A physical state is published for every processed group of measurements, stamped with the
// group's utime. While an input of the estimate (the bearing, the acceleration) has been
// silent for stale_after_ms (by the host's clock, the simulator's with sim time on, as far as
// this component's queue has got: diddy/queue_clock.hpp), a
// STOPPED state stamped with the clock is published every check, and the status says which
// sensor is silent until it comes back.
//
// Config: [pathfinder] in docs/configuration.md (or the section of its instance name; defaults
// from the thesis). The estimators are in docs/estimator.md.

#include "pathfinder.hpp"
#include "physical_state_message.hpp"
#include "planning_messages.hpp"
#include "problem_report.hpp"
#include "sensor_problem.hpp"
#include "pathfinder_config.hpp"
#include "text.hpp"
#include "whiteboard_source.hpp"
#include "writer_watch.hpp"

#include <diddy/channels.hpp>
#include <diddy/command_reply_t.hpp>
#include <diddy/traffic_grant_t.hpp>
#include <diddy/command_t.hpp>
#include <diddy/db_commit_t.hpp>
#include <diddy/dbwriter_status_t.hpp>
#include <diddy/engine_power_t.hpp>
#include <diddy/log_throttle.hpp>
#include <diddy/measurement_t.hpp>
#include <diddy/physical_state_t.hpp>
#include <diddy/queue_clock.hpp>
#include <diddy/register_component.hpp>

#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

namespace {

namespace logic = diddy::pathfinder;  // the bus-free part, pathfinder_logic

using SteadyClock = std::chrono::steady_clock;

// The writer's heartbeat is judged by the wall clock (WriterWatch).
int64_t wall_us() {
    return std::chrono::duration_cast<std::chrono::microseconds>(SteadyClock::now().time_since_epoch()).count();
}

class PathfinderComponent final : public diddy::Component {
public:
    explicit PathfinderComponent(diddy::Context& context)
        : Component(context),
          settings_(logic::settings_from_config(config(), context.robot())),
          pathfinder_(settings_.logic) {
        if (settings_.whiteboard) {
            whiteboard_ = std::make_unique<logic::WhiteboardSource>(settings_.database, context.robot());
        }
    }

    diddy::Result on_start() override {
        clock_.start();
        if (whiteboard_) {
            context().subscribe<diddy::db_commit_t>(settings_.commit_channel,
                                                    [this](const diddy::db_commit_t& commit) { on_commit(commit); });
            context().subscribe<diddy::dbwriter_status_t>(
                diddy::channel::dbwriter_status, [this](const diddy::dbwriter_status_t& status) {
                    if (whiteboard_->is_this_whiteboard(status.database, status.whiteboard_id)) {
                        writer_.on_status(status.stopping, wall_us());
                    }
                });
        } else {
            context().subscribe<diddy::measurement_t>(settings_.measurement_channel,
                                                      [this](const diddy::measurement_t& message) {
                                                          on_reading(logic::reading_of(message), settings_.measurement_channel);
                                                      });
        }
        context().subscribe<diddy::command_t>(settings_.command_channel,
                                              [this](const diddy::command_t& message) { on_command(message); });
        if (settings_.logic.traffic) {
            context().subscribe<diddy::traffic_grant_t>(context().channel(diddy::channel::traffic),
                                                        [this](const diddy::traffic_grant_t& grant) { on_grant(grant); });
        }
        context().subscribe<diddy::engine_power_t>(
            context().channel(diddy::channel::engine_power), [this](const diddy::engine_power_t& power) {
            const int64_t now = clock_.now_utime();
            follow_clock(now);
            if (auto refused = pathfinder_.on_engine_power(
                    power.utime, {static_cast<double>(power.left), static_cast<double>(power.right)}, now)) {
                context().report_implausible(context().channel(diddy::channel::engine_power), *refused);
            }
        });
        context().every(std::chrono::milliseconds(settings_.stale_check_period_ms), [this] { check_sensors(); });
        if (pathfinder_.planner()) {
            // The route and the costmap for whoever joins later (the panel), the costmap only when it changed.
            context().every(std::chrono::seconds(1), [this] {
                publish_route(diddy::route_t::NONE, "");
                publish_costmap();
            });
            log().info("planning on {}: the footprint {} x {} m inflated to {} m", settings_.logic.planning.map_file,
                       settings_.logic.planning.footprint.length, settings_.logic.planning.footprint.width,
                       settings_.logic.planning.costmap.inflation_radius_m);
        }
        update_problem();
        const logic::Estimate& estimate = pathfinder_.estimate();
        log().info("estimator {}; motor model: {}", logic::estimator_name(pathfinder_.estimator_kind()), settings_.motor_model);
        return diddy::Result::success(
            "at (" + logic::number_text(estimate.x) + ", " + logic::number_text(estimate.y) + ") bearing " +
            logic::number_text(estimate.bearing_deg) + ", route of " +
            std::to_string(pathfinder_.route().waypoints().size()) + "; reading " +
            (whiteboard_ ? "the whiteboard " + whiteboard_->database().string() + " after each " + settings_.commit_channel
                         : settings_.measurement_channel) +
            " and " + settings_.command_channel +
            (settings_.logic.traffic ? ", driven by the grants on " + context().channel(diddy::channel::traffic) : "") +
            ", publishing " + settings_.physical_state_channel);
    }

    diddy::Result on_stop() override {
        if (whiteboard_) {
            const auto cursor = whiteboard_->cursor();
            log().info("read {} measurements of the whiteboard {}, up to id {}", whiteboard_rows_read_,
                       whiteboard_->database().string(), cursor ? cursor->last_read_id : 0);
        }
        return diddy::Result::success();
    }

    std::optional<std::string> save_state() override {
        logic::SavedState state = pathfinder_.save();
        if (whiteboard_) state.whiteboard = whiteboard_->cursor();
        return logic::to_json(state);
    }

    diddy::Result restore_state(const std::string& saved) override {
        logic::SavedState state;
        try {
            state = logic::saved_state_from_json(saved);
        } catch (const std::exception& error) {
            return diddy::Result::failure(std::string("cannot restore the pathfinder's saved state: ") + error.what());
        }
        for (const std::string& warning : pathfinder_.restore(state)) {
            log().warn("{}", warning);
        }
        if (whiteboard_ && state.whiteboard) whiteboard_->restore(*state.whiteboard);
        log().info("restored: at ({}, {}) bearing {}, route of {}{}", logic::number_text(state.estimate.x),
                   logic::number_text(state.estimate.y), logic::number_text(state.estimate.bearing_deg),
                   pathfinder_.route().waypoints().size(),
                   state.whiteboard ? ", whiteboard read up to measurement " + std::to_string(state.whiteboard->last_read_id)
                                    : std::string());
        return diddy::Result::success();
    }

private:
    // The thesis's READ_READY: read what this commit made readable, oldest first.
    void on_commit(const diddy::db_commit_t& message) {
        const logic::CommitOutcome outcome = whiteboard_->on_commit(
            {message.last_measurement_id, message.n_measurements, message.whiteboard_id, message.database});
        if (!outcome.implausible.empty()) {
            context().report_implausible(settings_.commit_channel, outcome.implausible);
        }
        if (outcome.kind != logic::CommitOutcome::Kind::other_whiteboard) {
            writer_.on_commit(!outcome.readings.empty(), wall_us());  // its writer is there
        }
        if (outcome.kind == logic::CommitOutcome::Kind::read) {
            if (outcome.started) {
                log().info("reading the whiteboard {} ({}): {} measurements in the first commit read",
                           whiteboard_->database().string(), message.whiteboard_id, outcome.readings.size());
            }
            whiteboard_problem_.clear();
            whiteboard_rows_read_ += outcome.readings.size();
            for (const logic::Reading& reading : outcome.readings) on_reading(reading, settings_.commit_channel);
        } else if (!whiteboard_->cursor()) {
            whiteboard_problem_ = outcome.message;  // not reading yet: say why
        } else if (outcome.kind == logic::CommitOutcome::Kind::unreadable && diddy::worth_logging(++unreadable_)) {
            log().error("{} ({} times so far)", outcome.message, unreadable_);
        }
        update_problem();
    }

    void on_reading(const logic::Reading& reading, const std::string& channel) {
        const int64_t now = clock_.now_utime();
        follow_clock(now);
        const logic::MeasurementOutcome outcome = pathfinder_.on_measurement(reading, now);
        if (!outcome.implausible.empty()) {
            context().report_implausible(channel, outcome.implausible);
            return;
        }
        if (!outcome.rejection.empty()) {
            if (diddy::worth_logging(static_cast<uint64_t>(pathfinder_.rejected_measurements()))) {
                log().warn("rejected measurement from '{}' seq {} utime {}: {} ({} rejected so far)", reading.sensor,
                           reading.seq, reading.utime, outcome.rejection, pathfinder_.rejected_measurements());
            }
            return;
        }
        if (outcome.route_change) on_route_change(*outcome.route_change);
        log_range_fixes();
        if (outcome.late_used && diddy::worth_logging(static_cast<uint64_t>(pathfinder_.late_samples_used()))) {
            log().info("used a late measurement from '{}' seq {} utime {}: filtered again from its group ({} so far)",
                       reading.sensor, reading.seq, reading.utime, pathfinder_.late_samples_used());
        }
        if (outcome.sensors_back) {
            // A sensor that drops out again and again would log this at every return.
            if (diddy::worth_logging(++silences_ended_)) {
                log().info("every sensor is heard again: navigating again ({} silences so far)", silences_ended_);
            }
            update_problem();
        }
        for (const logic::ProcessedGroup& processed : outcome.processed) {
            if (!processed.turn_given_up.empty()) {
                log().warn("{}", processed.turn_given_up);  // once: the route is dropped, the next turn needs a command
                update_problem();
            }
            for (const logic::Waypoint& waypoint : processed.decision.reached) {
                if (waypoint.via) continue;  // a planner's point on the way: the log would fill with them
                log().info("reached waypoint ({}, {}) at ({}, {})", logic::number_text(waypoint.x),
                           logic::number_text(waypoint.y), logic::number_text(processed.state.estimate.x),
                           logic::number_text(processed.state.estimate.y));
            }
            if (processed.decision.uncertain) {
                uncertain_arrival_ = processed.state.arrival->problem;
                log().warn("{}", uncertain_arrival_);
                update_problem();
            } else if (!processed.decision.reached.empty()) {
                if (!uncertain_arrival_.empty()) {
                    uncertain_arrival_.clear();
                    update_problem();
                }
            }
            if (!processed.decision.reached.empty() && !processed.state.destination) {
                log().info("route finished: stopping");
            }
            if (processed.state.movement_state != processed.previous_movement_state) {
                log().debug("{} -> {} at ({}, {}) bearing {}", logic::movement_state_name(processed.previous_movement_state),
                            logic::movement_state_name(processed.state.movement_state),
                            logic::number_text(processed.state.estimate.x), logic::number_text(processed.state.estimate.y),
                            logic::number_text(processed.state.estimate.bearing_deg));
            }
            if (processed.safety_stop != safety_stop_) {
                safety_stop_ = processed.safety_stop;
                if (!safety_stop_.empty() && diddy::worth_logging(++safety_stops_)) {
                    log().warn("{} ({} stops so far)", safety_stop_, safety_stops_);
                }
                update_problem();
            }
            if (!processed.backed_off.empty()) log().info("{}", processed.backed_off);
            if (processed.route_change) on_route_change(*processed.route_change, /*always_log=*/true);  // rare
            // While an input is silent the robot is held stopped; a late group must not restart it.
            if (!pathfinder_.sensors_stale()) {
                publish(processed.state);
            }
        }
    }

    // Localisation against the map: its first fix, and the readings it did not use, throttled.
    void log_range_fixes() {
        const logic::RangeFixCounts& fixes = pathfinder_.range_fixes();
        if (fixes.used > 0 && logged_fixes_.used == 0) {
            log().info("localising against {}: the first range reading corrected the estimate", settings_.logic.planning.map_file);
        }
        const auto unused = [](const logic::RangeFixCounts& c) { return c.refused + c.too_late; };
        for (int64_t n = unused(logged_fixes_) + 1; n <= unused(fixes); ++n) {
            if (!diddy::worth_logging(static_cast<uint64_t>(n))) continue;
            log().info("range readings not used for the estimate: {} the map does not explain (beyond localise_gate_sd: "
                       "something not on the map nearer, another robot say), {} too late; {} used",
                       fixes.refused, fixes.too_late, fixes.used);
        }
        for (int64_t n = logged_fixes_.relocalised + 1; n <= fixes.relocalised; ++n) {
            if (!diddy::worth_logging(static_cast<uint64_t>(n))) continue;
            log().warn("the estimate is off the map ({} times so far): {} readings in a row refused, from two sensors or "
                       "more, most of one's further than the map's wall; widening its uncertainty until the walls place it again "
                       "(relocalise_after_refusals)",
                       fixes.relocalised, settings_.logic.localisation.relocalise.after_refusals);
        }
        logged_fixes_ = fixes;
    }

    void publish(const logic::PhysicalState& state) {
        context().publish(settings_.physical_state_channel, logic::physical_state_message(state, pathfinder_));
    }

    void on_grant(const diddy::traffic_grant_t& message) {
        logic::TrafficGrant grant;
        grant.move_id = message.move_id;
        grant.to_goal = message.to_goal;
        for (const auto& point : message.points) grant.points.emplace_back(point.x, point.y);
        if (pathfinder_.on_grant(grant)) {
            log().debug("grant {} of move {}: {} points{}", message.grant_id, message.move_id, message.n_points,
                        message.to_goal ? ", to the goal" : "");
        }
    }

    void on_command(const diddy::command_t& message) {
        const logic::CommandAnswer answer =
            pathfinder_.on_command({message.action, message.x, message.y, message.request_id});
        diddy::command_reply_t reply{};
        reply.utime = clock_.now_utime();
        reply.request_id = message.request_id;
        reply.pathfinder = context().name();
        reply.accepted = answer.outcome.accepted;
        reply.message = answer.outcome.message;
        reply.waypoints = static_cast<int32_t>(pathfinder_.route().waypoints().size());
        for (const auto& point : answer.planned) reply.route.push_back({point.x, point.y});
        reply.n_route = static_cast<int32_t>(reply.route.size());
        context().publish(context().channel(diddy::channel::command_reply), reply);
        if (!answer.planned.empty() && !answer.repeated) {
            route_request_id_ = message.request_id;
            publish_route(diddy::route_t::PLANNED, answer.outcome.message);
        }
        if (answer.repeated) {
            return;  // the sender did not hear the first answer: it has been logged
        }
        if (answer.outcome.accepted) {
            log().info("{}", answer.outcome.message);
        } else if (diddy::worth_logging(++refused_commands_)) {
            log().warn("{} ({} commands refused so far)", answer.outcome.message, refused_commands_);
        }
        update_problem();  // an accepted command ends a turn given up
    }

    // A range reading blocked the route, or a back-off ended: planned again, or given up (boxed in).
    void on_route_change(const logic::RouteChange& change, bool always_log = false) {
        if (change.blocked) {
            log().warn("{}", change.message);
        } else if (always_log || diddy::worth_logging(static_cast<uint64_t>(pathfinder_.replans()))) {
            log().info("{}", change.message);
        }
        publish_route(change.blocked ? diddy::route_t::BLOCKED : diddy::route_t::REPLANNED, change.message);
        publish_costmap();
        update_problem();
    }

    // The route still to drive; `state` NONE says only what it is (the 1 Hz report).
    void publish_route(int8_t state, const std::string& message) {
        const auto& route = pathfinder_.route().waypoints();
        if (state == diddy::route_t::NONE) {
            state = !pathfinder_.route_problem().empty() ? diddy::route_t::BLOCKED
                                                         : (route.empty() ? diddy::route_t::NONE : diddy::route_t::PLANNED);
        }
        const std::string& said = message.empty() && state == diddy::route_t::BLOCKED ? pathfinder_.route_problem() : message;
        const logic::Estimate& estimate = pathfinder_.estimate();
        context().publish(context().channel(diddy::channel::route),
                          logic::route_message(clock_.now_utime(), context().name(), route_request_id_, state, said,
                                               {estimate.x, estimate.y}, route));
    }

    // At most once a second (the timer), and at once when a reading changed the route.
    void publish_costmap() {
        const auto* planner = pathfinder_.planner();
        if (!planner || planner->costmap().revision() == costmap_revision_published_) return;
        costmap_revision_published_ = planner->costmap().revision();
        context().publish(context().channel(diddy::channel::costmap),
                          logic::costmap_message(clock_.now_utime(), context().name(), *planner));
    }

    void follow_clock(int64_t now) {
        if (auto reset = pathfinder_.follow_clock(now)) {
            log().warn("{}", *reset);  // the first time and every 1000th (Pathfinder::follow_clock)
        }
    }

    void check_sensors() {
        const int64_t now = clock_.now_utime();
        follow_clock(now);
        pathfinder_.check_sensors(now);
        update_problem();  // ProblemReport says when the status changes
        // Every check while silent: one lost UDP message must not leave the robot driving.
        if (pathfinder_.sensors_stale()) {
            publish(pathfinder_.stopped_state(now));
        }
    }

    // What the status shows: a silence first (the robot is stopped), else why the whiteboard
    // is not read (yet), else a turn given up, else an uncertain arrival, else nothing.
    void update_problem() {
        const int64_t now = clock_.now_utime();
        std::string identity;
        std::string problem;
        if (whiteboard_) writer_.clock_seen(now);
        if (pathfinder_.sensors_stale()) {
            logic::SourceFacts source;
            source.whiteboard = whiteboard_ != nullptr;
            if (whiteboard_) {
                source.database = whiteboard_->database().string();
                source.writer = writer_.facts(wall_us());
            }
            const auto silences = pathfinder_.silences(now);
            problem = logic::silence_problem(silences, settings_.logic.stale_after_us, source);
            identity = logic::silence_identity(silences, settings_.logic.stale_after_us, source);
        } else {
            if (!whiteboard_problem_.empty()) {
                problem = whiteboard_problem_;
            } else if (whiteboard_ && !whiteboard_->cursor()) {
                problem = logic::before_first_commit_problem(writer_, now, wall_us(), whiteboard_->database().string(),
                                                             settings_.commit_channel);
            }
            if (problem.empty()) problem = pathfinder_.turn_problem();
            if (problem.empty()) problem = pathfinder_.route_problem();
            if (problem.empty()) problem = safety_stop_;
            if (problem.empty()) problem = uncertain_arrival_;
            identity = logic::problem_identity(problem);
        }
        if (const auto changed = problem_report_.update(identity, problem, now)) {
            context().report_problem(*changed);
        }
    }

    const logic::ComponentSettings settings_;
    logic::Pathfinder pathfinder_;
    std::unique_ptr<logic::WhiteboardSource> whiteboard_;  // source = "whiteboard"
    std::string whiteboard_problem_;                       // why a commit could not be read (yet)
    logic::WriterWatch writer_;                            // its diddy-dbwriter (source = "whiteboard")
    logic::ProblemReport problem_report_;
    std::string uncertain_arrival_;  // the last waypoint reached was reached as far as could be known
    uint64_t whiteboard_rows_read_ = 0;  // by this instance, since it was loaded
    uint64_t unreadable_ = 0;
    uint64_t refused_commands_ = 0;
    uint64_t silences_ended_ = 0;
    std::string safety_stop_;  // why the safety layer holds the robot now, "" while it does not
    uint64_t safety_stops_ = 0;
    logic::RangeFixCounts logged_fixes_;  // as last logged (log_range_fixes)
    int64_t route_request_id_ = 0;  // the command the route being driven was planned for
    // The costmap's revision last published; none yet, so the first report sends it.
    uint64_t costmap_revision_published_ = UINT64_MAX;
    diddy::QueueClock clock_{context()};  // silences are judged by it, not by the host's clock
};

}  // namespace

DIDDY_REGISTER_COMPONENT(PathfinderComponent, "pathfinder", "1.0.0")
