// pathfinder: estimates where the robot is from its sensors and decides how it moves to
// the next waypoint (the thesis's PathFinder module: PhysicalStateHandler, CommandHandler
// and PathHandler). The logic lives in pathfinder_logic (pathfinder.hpp); this file only
// reads the config and moves messages between the bus and it.
//
//   DIDDY_MEASUREMENT (measurement_t) --> estimate + decision --> DIDDY_PHYSICAL_STATE (physical_state_t)
//   DIDDY_COMMAND (command_t)         --> route
//
// A physical state is published for every processed group of measurements, stamped with the
// group's utime. When no measurement has arrived for stale_after_ms (by the host's clock, the
// simulator's with sim time on), a STOPPED state stamped with the clock is published every
// stale check, and the component's status shows the problem until measurements come back.
//
// Config ([pathfinder], or the section of its instance name), defaults from the thesis:
//   start_x = 1.0, start_y = 1.0     m, where the robot starts (world frame: x east, y north)
//   start_bearing_deg = 90.0         compass, until the first bearing arrives
//   destination_margin_m = 0.10      how close, in x and in y, counts as arrived
//   bearing_margin_deg = 5.0         how far off the optimal bearing still counts as on course
//   aim_margin_deg = 1.0             once rotating, how close to the optimal bearing to turn
//                                    (= bearing_margin_deg for the thesis's stop-go behaviour)
//   moving_threshold_mps = 0.001     slower than this counts as standing still
//   arena_min_x = 0.0, arena_min_y = 0.0, arena_max_x = 10.0, arena_max_y = 10.0
//                                    m, destinations outside are refused
//   max_route_waypoints = 1000       APPEND beyond this is refused
//   max_acceleration_mps2 = 100.0    an |x| load beyond this is refused as implausible
//   group_by_utime = true            process the magnetometer's and accelerometer's samples of one
//                                    utime together, in a fixed order (deterministic)
//   stale_after_ms = 500             sensors silent this long -> robot stopped
//   stale_check_period_ms = 50       how often to check
//   measurement_channel = "DIDDY_MEASUREMENT", command_channel = "DIDDY_COMMAND",
//   physical_state_channel = "DIDDY_PHYSICAL_STATE"
//   source = "whiteboard"            where measurements come from: "whiteboard" (the thesis's design:
//                                    after every DIDDY_DB_COMMIT, the rows newer than those seen,
//                                    read from the database diddy-dbwriter writes) or "direct"
//                                    (DIDDY_MEASUREMENT itself, the alternative of thesis 9.2.3)
//   database = "diddy-whiteboard.db" the whiteboard, opened read-only (source = "whiteboard")
//   commit_channel = "DIDDY_DB_COMMIT"

#include "pathfinder.hpp"
#include "text.hpp"

#include "whiteboard_reader.hpp"

#include <diddy/channels.hpp>
#include <diddy/command_t.hpp>
#include <diddy/db_commit_t.hpp>
#include <diddy/measurement_t.hpp>
#include <diddy/physical_state_t.hpp>
#include <diddy/register_component.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

namespace {

namespace logic = diddy::pathfinder;  // the bus-free part, pathfinder_logic

static_assert(static_cast<int>(logic::MovementState::stopped) == diddy::physical_state_t::STOPPED);
static_assert(static_cast<int>(logic::MovementState::forward) == diddy::physical_state_t::FORWARD);
static_assert(static_cast<int>(logic::MovementState::breaking) == diddy::physical_state_t::BREAKING);
static_assert(static_cast<int>(logic::MovementState::rotate_left) == diddy::physical_state_t::ROTATE_LEFT);
static_assert(static_cast<int>(logic::MovementState::rotate_right) == diddy::physical_state_t::ROTATE_RIGHT);
static_assert(logic::route_action::go_to == diddy::command_t::GOTO);
static_assert(logic::route_action::append == diddy::command_t::APPEND);
static_assert(logic::route_action::cancel == diddy::command_t::CANCEL);

class Settings {
public:
    explicit Settings(const diddy::Config& config) : config_(config) {}

    double number(const std::string& key, double fallback) const {
        const double value = config_.get<double>(key, fallback);
        require(std::isfinite(value), key, logic::number_text(value), "a finite number");
        return value;
    }
    double positive(const std::string& key, double fallback) const {
        const double value = number(key, fallback);
        require(value > 0.0, key, logic::number_text(value), "a number above 0");
        return value;
    }
    int64_t positive_integer(const std::string& key, int64_t fallback) const {
        const int64_t value = config_.get<int64_t>(key, fallback);
        require(value > 0, key, std::to_string(value), "an integer above 0");
        return value;
    }
    void require(bool ok, const std::string& key, const std::string& found, const std::string& expected) const {
        if (!ok) {
            throw diddy::ConfigError("config [" + config_.section() + "] " + key + ": expected " + expected +
                                     ", found " + found + "; fix the value in the host's config file");
        }
    }

private:
    const diddy::Config& config_;
};

logic::PathfinderSettings read_settings(const diddy::Config& config) {
    const Settings read(config);
    logic::PathfinderSettings settings;
    settings.estimator.start_x = read.number("start_x", 1.0);
    settings.estimator.start_y = read.number("start_y", 1.0);
    settings.estimator.start_bearing_deg = read.number("start_bearing_deg", 90.0);
    settings.navigation.destination_margin_m = read.positive("destination_margin_m", 0.10);
    settings.navigation.bearing_margin_deg = read.positive("bearing_margin_deg", 5.0);
    read.require(settings.navigation.bearing_margin_deg < 180.0, "bearing_margin_deg",
                 logic::number_text(settings.navigation.bearing_margin_deg), "a number below 180");
    settings.navigation.aim_margin_deg = read.positive("aim_margin_deg", 1.0);
    read.require(settings.navigation.aim_margin_deg <= settings.navigation.bearing_margin_deg, "aim_margin_deg",
                 logic::number_text(settings.navigation.aim_margin_deg), "a number no larger than bearing_margin_deg");
    settings.navigation.moving_threshold_mps = read.positive("moving_threshold_mps", 0.001);
    settings.arena.min_x = read.number("arena_min_x", 0.0);
    settings.arena.min_y = read.number("arena_min_y", 0.0);
    settings.arena.max_x = read.number("arena_max_x", 10.0);
    settings.arena.max_y = read.number("arena_max_y", 10.0);
    read.require(settings.arena.min_x < settings.arena.max_x, "arena_max_x", logic::number_text(settings.arena.max_x),
                 "a number above arena_min_x (" + logic::number_text(settings.arena.min_x) + ")");
    read.require(settings.arena.min_y < settings.arena.max_y, "arena_max_y", logic::number_text(settings.arena.max_y),
                 "a number above arena_min_y (" + logic::number_text(settings.arena.min_y) + ")");
    settings.max_route_waypoints = static_cast<std::size_t>(read.positive_integer("max_route_waypoints", 1000));
    settings.limits.max_acceleration_mps2 = read.positive("max_acceleration_mps2", 100.0);
    settings.group_by_utime = config.get<bool>("group_by_utime", true);
    settings.stale_after_us = read.positive_integer("stale_after_ms", 500) * 1000;
    return settings;
}

logic::Reading reading_of(const diddy::whiteboard::StoredMeasurement& stored) {
    logic::Reading reading;
    reading.utime = stored.utime;
    reading.sensor = stored.sensor;
    reading.seq = stored.seq;
    reading.loads.reserve(stored.loads.size());
    for (const auto& [description, value] : stored.loads) {
        reading.loads.push_back({description, value});
    }
    return reading;
}

logic::Reading reading_of(const diddy::measurement_t& message) {
    logic::Reading reading;
    reading.utime = message.utime;
    reading.sensor = message.sensor;
    reading.seq = message.seq;
    reading.loads.reserve(message.loads.size());
    for (const diddy::dataload_t& load : message.loads) {
        reading.loads.push_back({load.description, load.value});
    }
    return reading;
}

diddy::physical_state_t message_of(const logic::PhysicalState& state) {
    diddy::physical_state_t message{};
    message.utime = state.utime;
    message.x = state.estimate.x;
    message.y = state.estimate.y;
    message.bearing_deg = state.estimate.bearing_deg;
    message.velocity = state.estimate.velocity_mps;
    message.acceleration = state.estimate.acceleration_mps2;
    message.movement_state = static_cast<int8_t>(state.movement_state);
    message.has_destination = state.destination.has_value();
    // 0 rather than NaN without a destination: JSON (the panel) has no NaN.
    message.dest_x = state.destination ? state.destination->x : 0.0;
    message.dest_y = state.destination ? state.destination->y : 0.0;
    return message;
}

class PathfinderComponent final : public diddy::Component {
public:
    explicit PathfinderComponent(diddy::Context& context)
        : Component(context),
          settings_(read_settings(config())),
          stale_check_period_ms_(Settings(config()).positive_integer("stale_check_period_ms", 50)),
          measurement_channel_(config().get<std::string>("measurement_channel", diddy::channel::measurement)),
          command_channel_(config().get<std::string>("command_channel", diddy::channel::command)),
          physical_state_channel_(
              config().get<std::string>("physical_state_channel", diddy::channel::physical_state)),
          source_(config().get<std::string>("source", "whiteboard")),
          database_(config().get<std::string>("database", "diddy-whiteboard.db")),
          commit_channel_(config().get<std::string>("commit_channel", diddy::channel::db_commit)),
          pathfinder_(settings_) {
        if (source_ != "direct" && source_ != "whiteboard") {
            throw diddy::ConfigError("config [" + config().section() + "] source = '" + source_ +
                                     "': expected \"direct\" or \"whiteboard\"");
        }
    }

    diddy::Result on_start() override {
        if (source_ == "whiteboard") {
            context().subscribe<diddy::db_commit_t>(commit_channel_,
                                                    [this](const diddy::db_commit_t& commit) { on_commit(commit); });
        } else {
            context().subscribe<diddy::measurement_t>(
                measurement_channel_, [this](const diddy::measurement_t& message) { on_reading(reading_of(message)); });
        }
        context().subscribe<diddy::command_t>(command_channel_,
                                              [this](const diddy::command_t& message) { on_command(message); });
        context().every(std::chrono::milliseconds(stale_check_period_ms_), [this] { check_sensors(); });
        const logic::Estimate& estimate = pathfinder_.estimate();
        return diddy::Result::success(
            "at (" + logic::number_text(estimate.x) + ", " + logic::number_text(estimate.y) + ") bearing " +
            logic::number_text(estimate.bearing_deg) + ", route of " + std::to_string(pathfinder_.route().waypoints().size()) +
            "; reading " + (source_ == "whiteboard" ? "the whiteboard " + database_ + " after each " + commit_channel_
                                                    : measurement_channel_) +
            " and " + command_channel_ + ", publishing " + physical_state_channel_);
    }

    std::optional<std::string> save_state() override { return logic::to_json(pathfinder_.save()); }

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
        log().info("restored: at ({}, {}) bearing {}, route of {}", logic::number_text(state.estimate.x),
                   logic::number_text(state.estimate.y), logic::number_text(state.estimate.bearing_deg),
                   pathfinder_.route().waypoints().size());
        return diddy::Result::success();
    }

private:
    // The thesis's READ_READY: read what this commit made readable, oldest first.
    void on_commit(const diddy::db_commit_t& commit) {
        try {
            if (!whiteboard_) {
                whiteboard_ = std::make_unique<diddy::whiteboard::WhiteboardReader>(database_);
                // A fresh pathfinder starts at this commit: older rows are earlier runs.
                last_read_id_ = std::max<int64_t>(last_read_id_, commit.last_measurement_id - commit.n_measurements);
                log().info("reading the whiteboard {} from measurement {} on", database_, last_read_id_ + 1);
            }
            if (commit.last_measurement_id <= last_read_id_) {
                return;
            }
            for (const auto& stored : whiteboard_->read_between(last_read_id_, commit.last_measurement_id)) {
                on_reading(reading_of(stored));
            }
            last_read_id_ = commit.last_measurement_id;
            whiteboard_problem_shown_ = false;
        } catch (const diddy::whiteboard::WhiteboardError& error) {
            whiteboard_.reset();  // open it anew at the next commit
            if (!whiteboard_problem_shown_) {
                log().error("{}", error.what());
                whiteboard_problem_shown_ = true;
            }
        }
    }

    void on_reading(const logic::Reading& reading) {
        const int64_t now = context().clock().now_utime();
        const logic::MeasurementOutcome outcome = pathfinder_.on_measurement(reading, now);
        if (!outcome.rejection.empty()) {
            const int64_t rejected = pathfinder_.rejected_measurements();
            if (rejected == 1 || rejected % 1000 == 0) {
                log().warn("rejected measurement from '{}' seq {} utime {}: {} ({} rejected so far)", reading.sensor,
                           reading.seq, reading.utime, outcome.rejection, rejected);
            }
            return;
        }
        if (outcome.sensors_back) {
            log().info("measurements are back: navigating again");
            context().report_problem("");
        }
        for (const logic::ProcessedGroup& processed : outcome.processed) {
            for (const logic::Waypoint& waypoint : processed.decision.reached) {
                log().info("reached waypoint ({}, {}) at ({}, {})", logic::number_text(waypoint.x),
                           logic::number_text(waypoint.y), logic::number_text(processed.state.estimate.x),
                           logic::number_text(processed.state.estimate.y));
            }
            if (!processed.decision.reached.empty() && !processed.state.destination) {
                log().info("route finished: stopping");
            }
            if (processed.state.movement_state != last_movement_state_) {
                log().debug("{} -> {} at ({}, {}) bearing {}", logic::movement_state_name(last_movement_state_),
                            logic::movement_state_name(processed.state.movement_state),
                            logic::number_text(processed.state.estimate.x), logic::number_text(processed.state.estimate.y),
                            logic::number_text(processed.state.estimate.bearing_deg));
                last_movement_state_ = processed.state.movement_state;
            }
            // While stale the robot is held stopped; a late group must not restart it.
            if (!pathfinder_.sensors_stale()) {
                context().publish(physical_state_channel_, message_of(processed.state));
            }
        }
    }

    void on_command(const diddy::command_t& message) {
        const logic::CommandOutcome outcome = pathfinder_.on_command({message.action, message.x, message.y});
        if (outcome.accepted) {
            log().info("{}", outcome.message);
        } else {
            log().warn("{}", outcome.message);
        }
    }

    void check_sensors() {
        const int64_t now = context().clock().now_utime();
        const logic::StaleWatch::Change change = pathfinder_.check_sensors(now);
        if (change == logic::StaleWatch::Change::became_stale) {
            const std::string problem =
                "no measurement for " + std::to_string(pathfinder_.silence_us(now) / 1000) +
                " ms (stale_after_ms = " + std::to_string(settings_.stale_after_us / 1000) + "): robot stopped" +
                (source_ == "whiteboard" ? "; no new rows after " + commit_channel_ + ": is diddy-dbwriter running?" : "");
            log().warn("{}", problem);
            context().report_problem(problem);
        } else if (change == logic::StaleWatch::Change::became_fresh) {
            log().info("measurements are fresh again: navigating again");
            context().report_problem("");
        }
        // Every check while stale: one lost UDP message must not leave the robot driving.
        if (pathfinder_.sensors_stale()) {
            context().publish(physical_state_channel_, message_of(pathfinder_.stopped_state(now)));
        }
    }

    const logic::PathfinderSettings settings_;
    const int64_t stale_check_period_ms_;
    const std::string measurement_channel_;
    const std::string command_channel_;
    const std::string physical_state_channel_;
    const std::string source_;
    const std::string database_;
    const std::string commit_channel_;
    logic::Pathfinder pathfinder_;
    logic::MovementState last_movement_state_ = logic::MovementState::stopped;
    std::unique_ptr<diddy::whiteboard::WhiteboardReader> whiteboard_;  // opened at the first commit
    int64_t last_read_id_ = 0;
    bool whiteboard_problem_shown_ = false;
};

}  // namespace

DIDDY_REGISTER_COMPONENT(PathfinderComponent, "pathfinder", "1.0.0")
