// simulator: the true robot, which the estimator never sees (thesis 7.1-7.3.3 and 8.1.7).
// It drives with the engine power on DIDDY_ENGINE_POWER and publishes what the sensors on it
// measure (DIDDY_RAW_MAG, one sample per magnetometer, each with its own `sensor` name;
// DIDDY_RAW_ACCEL as "sim_accel"; DIDDY_RAW_RANGE as "sim_ultraborg", one per ultrasonic module
// fired at the step), its true pose (DIDDY_GROUND_TRUTH), the battery
// (DIDDY_BATTERY, once a second of sim time) and, with sim time on, the time (DIDDY_CLOCK).
// A fault schedule makes sensors fail and the battery drain at given moments of sim time,
// each logged once as it takes effect ("fault at 20.00 s: sim_mag goes silent"); the motors
// drain the battery too, and the chargers of a lane drawing charge it (battery_model.hpp).
// The logic lives in simulator_logic (stepper.hpp says when it steps, fault_schedule.hpp what
// a fault does); this file is the bus.
//
// Config: [simulator] in docs/configuration.md (every key optional; the sensor profile and the
// fault schedule there too, the models in docs/simulator-sensors.md). In lockstep the simulator
// waits after every step until the host's components have handled what it set off
// (Context::when_settled), and for the engine power when every sample due was published, but
// those a silent fault keeps back.
//
// A world of robots ([[simulator.robots]]): each robot publishes and listens on its own channels
// (DIDDY_RAW_MAG/r1, DIDDY_ENGINE_POWER/r1, ...), one DIDDY_CLOCK ticks for all of them, and
// a robot that runs into another stops as at a wall (stepper.hpp).

#include "fleet_from_config.hpp"
#include "obstacle_world.hpp"
#include "raw_sample_messages.hpp"
#include "settings_from_config.hpp"
#include "stepper.hpp"

#include <diddy/battery_t.hpp>
#include <diddy/channels.hpp>
#include <diddy/engine_power_t.hpp>
#include <diddy/ground_truth_t.hpp>
#include <diddy/log_throttle.hpp>
#include <diddy/register_component.hpp>
#include <diddy/sim_clock_t.hpp>
#include <diddy/sim_obstacle_t.hpp>
#include <diddy/sim_world_t.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>
#include <unistd.h>

namespace {

using diddy::simulator::StepOutput;
using diddy::simulator::Stepper;
using diddy::simulator::TimeMode;

class Simulator final : public diddy::Component {
public:
    explicit Simulator(diddy::Context& context)
        : Component(context),
          settings_(diddy::simulator::settings_from_config(config())),
          stepper_(settings_, diddy::simulator::time_mode(context.clock().simulated(), settings_.rate),
                   [this](const StepOutput& step) { publish(step); }) {
        if (!settings_.robots.empty() && !context.robot().empty()) {
            throw diddy::ConfigError("config [" + config().section() + "]: robot = \"" + context.robot() +
                                     "\", but the simulator's robots are its [[" + config().section() +
                                     ".robots]] tables, each on its own channels; remove robot (or [host] robot)");
        }
        for (std::size_t i = 0; i < stepper_.robot_count(); ++i) {
            channels_.emplace_back(channels_of(i));
            // Each robot's UltraBorg draws its own noise, as its other sensors do (the robot with
            // no name: the world's seed, as before).
            const diddy::simulator::RobotStart start{stepper_.robot_name(i), settings_.start};
            ultraborgs_.emplace_back(settings_.ultrasonic, settings_.step_us(),
                                     diddy::simulator::robot_settings(settings_, start).seed);
        }
        reported_.resize(stepper_.robot_count());
        if (settings_.map) obstacles_.emplace(settings_.map, settings_.obstacles);
        if (stepper_.mode() == TimeMode::lockstep) {
            // Each step waits until the host has handled all it set off (in-host delivery), so
            // a step with a dropped sample cannot race the next.
            stepper_.set_settle([this](int64_t utime) {
                this->context().when_settled([this, utime] { stepper_.on_settled(utime); });
            });
        }
    }

    diddy::Result on_start() override {
        for (std::size_t i = 0; i < channels_.size(); ++i) {
            context().subscribe<diddy::engine_power_t>(
                channels_[i].engine_power,
                [this, i](const diddy::engine_power_t& power) { on_engine_power(i, power); });
        }
        context().subscribe<diddy::sim_obstacle_t>(
            diddy::channel::sim_obstacle, [this](const diddy::sim_obstacle_t& request) { on_obstacle(request); });
        context().every_wall_clock(std::chrono::seconds(1), [this] { publish_world(0, {}); });
        // The simulator makes sim time, so its own timers run by the wall clock.
        const std::chrono::microseconds step(settings_.step_us());
        switch (stepper_.mode()) {
            case TimeMode::wall_clock:
                context().every_wall_clock(step, [this] { stepper_.tick(context().clock().now_utime()); });
                break;
            case TimeMode::sim_time:
                context().every_wall_clock(std::chrono::microseconds(std::max<int64_t>(
                                               1, std::llround(static_cast<double>(settings_.step_us()) / settings_.rate))),
                                           [this] { stepper_.tick(); });
                break;
            case TimeMode::lockstep:
                context().every_wall_clock(std::chrono::milliseconds(settings_.lockstep_poll_ms), [this] { poll(); });
                break;
        }
        if (started_before_) {
            stepper_.restore(stepper_.state());  // started again after a stop: go on from the last step
        } else {
            // Once: so that a user can set it beside what the estimator learned.
            log().info("{}", diddy::simulator::describe(stepper_.robot().draws(), settings_.magnetometers));
            if (const auto& battery = settings_.battery; !battery.chargers.empty()) {
                log().info("{} chargers from {}: a robot within {:g} m of one charges at {:g} V/s up to {:g} V",
                           battery.chargers.size(), settings_.lanes_file, battery.charger_reach_m,
                           battery.charge_v_per_s, battery.full_volts);
            }
        }
        started_before_ = true;
        stepper_.start(context().clock().now_utime());
        const auto& pose = stepper_.robot().pose();
        return diddy::Result::success(
            fmt::format("{}, step {} ms, a sample every {} steps, at ({:.2f}, {:.2f}) facing {:.1f}, deadman {} ms",
                        diddy::simulator::to_string(stepper_.mode()), settings_.step_ms,
                        settings_.steps_per_sample(), pose.x_m, pose.y_m, pose.bearing_deg, settings_.deadman_ms));
    }

    diddy::Result on_stop() override {
        const auto latency = stepper_.latency();
        for (std::size_t i = 0; i < stepper_.robot_count(); ++i) {
            const auto each = stepper_.latency(i);
            log().info("{}sensor-to-actuator latency: {} samples answered, p50 {} us, p99 {} us, max {} us", who(i),
                       each.count, each.p50_us, each.p99_us, each.max_us);
        }
        int64_t contacts = 0;
        uint64_t trips = 0;
        for (std::size_t i = 0; i < stepper_.robot_count(); ++i) {
            contacts += stepper_.robot(i).contacts();
            trips += stepper_.deadman_trips(i);
        }
        log().info("lockstep timeouts {}, clamped engine powers {}, ignored engine powers {}, deadman trips {}{}",
                   stepper_.lockstep_timeouts(), stepper_.clamped_powers(), stepper_.ignored_powers(), trips,
                   stepper_.robot_count() > 1 ? fmt::format(", contacts with walls, obstacles and robots {}", contacts)
                   : settings_.world          ? fmt::format(", contacts with walls and obstacles {}", contacts)
                                              : std::string());
        if (!settings_.latency_report_path.empty()) {
            write_latency_report(latency);
        }
        return diddy::Result::success();
    }

    std::optional<std::string> save_state() override {
        auto state = stepper_.state();
        if (obstacles_) state.obstacles = obstacles_->boxes();
        return diddy::simulator::to_json(state);
    }

    diddy::Result restore_state(const std::string& saved) override {
        try {
            const auto state = diddy::simulator::saved_state_from_json(saved);
            stepper_.restore(state);
            if (obstacles_ && state.obstacles) restore_obstacles(*state.obstacles);
            started_before_ = false;
        } catch (const std::invalid_argument& error) {
            return diddy::Result::failure(error.what());
        }
        return diddy::Result::success();
    }

private:
    // A robot's channels, made once: a step publishes on them at 100 Hz.
    struct RobotChannels {
        std::string raw_magnetometer, raw_accelerometer, raw_range, ground_truth, battery, engine_power;
    };
    RobotChannels channels_of(std::size_t robot) {
        const std::string& name = stepper_.robot_name(robot);
        // The robot with no name serves the instance's robot (its `robot`, or [host] robot).
        auto of = [&](const char* base) {
            return name.empty() ? context().channel(base) : diddy::channel::for_robot(base, name);
        };
        return {of(diddy::channel::raw_magnetometer), of(diddy::channel::raw_accelerometer),
                of(diddy::channel::raw_range), of(diddy::channel::ground_truth),
                of(diddy::channel::battery), of(diddy::channel::engine_power)};
    }
    // The world's other robots, which robot's range sensors see; null when it is alone.
    const diddy::simulator::RobotBodies* other_robots(std::size_t robot) {
        if (stepper_.robot_count() < 2) return nullptr;
        others_.footprint = settings_.footprint;
        others_.poses.clear();
        for (std::size_t j = 0; j < stepper_.robot_count(); ++j) {
            if (j == robot) continue;
            const auto& pose = stepper_.robot(j).pose();
            others_.poses.push_back({pose.x_m, pose.y_m, pose.bearing_deg});
        }
        return &others_;
    }

    // "r2: " before what a log line says of robot r2; "" for the robot with no name.
    std::string who(std::size_t robot) const {
        const std::string& name = stepper_.robot_name(robot);
        return name.empty() ? std::string() : name + ": ";
    }

    void publish(const StepOutput& step) {
        const std::size_t robot = step.robot;
        const RobotChannels& channels = channels_[robot];
        report_deadman(robot);
        report_contact(robot);
        for (const auto& fault : step.faults_taking_effect) {
            log().info("{}fault at {:.2f} s: {}", who(robot), fault.at_s, diddy::simulator::describe(fault));
        }
        if (stepper_.mode() != TimeMode::wall_clock && robot == 0) {  // one tick of the world's time
            diddy::sim_clock_t clock;
            clock.utime = step.utime;
            clock.rate = settings_.rate;
            if (clock_sender_.empty()) {  // which simulator ticks: a host follows one of them
                char machine[256] = {};
                gethostname(machine, sizeof machine - 1);
                clock_sender_ = fmt::format("{} (pid {} on {})", context().name(), getpid(), machine);
            }
            clock.sender = clock_sender_;
            context().publish(diddy::channel::clock, clock);
        }
        for (std::size_t i = 0; i < step.magnetic_fields_ut.size(); ++i) {
            if (const auto raw = diddy::simulator::raw_magnetometer_message(step, i, settings_)) {
                context().publish(channels.raw_magnetometer, *raw);
            }
        }
        if (const auto raw = diddy::simulator::raw_accelerometer_message(step)) {
            context().publish(channels.raw_accelerometer, *raw);
        }
        if (obstacles_) {  // on a map (ultrasonic modules need one): its walls and the obstacles now
            const auto echoes = ultraborgs_[robot].fire(step.step_index, step.pose, *obstacles_->world(),
                                                        other_robots(robot));
            for (const auto& raw : diddy::simulator::raw_range_messages(step, echoes)) {
                context().publish(channels.raw_range, raw);
            }
        }
        diddy::ground_truth_t truth;
        truth.utime = step.utime;
        truth.x = step.pose.x_m;
        truth.y = step.pose.y_m;
        truth.bearing_deg = step.pose.bearing_deg;
        truth.velocity = step.pose.velocity_mps;
        truth.angular_velocity_dps = step.pose.angular_velocity_dps;
        truth.in_contact = stepper_.robot(robot).in_contact();
        truth.contacts = stepper_.robot(robot).contacts();
        context().publish(channels.ground_truth, truth);
        if (step.battery_volts) {
            diddy::battery_t battery;
            battery.utime = step.utime;
            battery.source = "sim";
            battery.volts = *step.battery_volts;
            context().publish(channels.battery, battery);
        }
    }

    // Once per trip, as the motor drivers say it (their log and problem), throttled.
    // Each contact with a wall, when it begins (throttled as the other counts are).
    void report_contact(std::size_t index) {
        const auto& robot = stepper_.robot(index);
        int64_t& reported = reported_[index].contacts;
        if (robot.contacts() == reported) return;
        reported = robot.contacts();
        if (!robot.in_contact() || !diddy::worth_logging(static_cast<uint64_t>(reported))) return;
        const auto& pose = robot.pose();
        const std::string& robot_name = stepper_.robot_name(index);
        const std::string name = robot_name.empty() ? "the robot" : "robot " + robot_name;
        if (robot.robot_contact()) {
            log().warn("{} at ({:.2f}, {:.2f}) facing {:.1f} ran into robot {}: it stopped there ({} contacts so far)",
                       name, pose.x_m, pose.y_m, pose.bearing_deg, *robot.robot_contact(), reported);
            return;
        }
        const auto& wall = *robot.contact();
        log().warn("{} at ({:.2f}, {:.2f}) facing {:.1f} ran into {} at ({:.2f}, {:.2f}), pixel ({}, {}) "
                   "of {}: it stopped there ({} contacts so far)",
                   name, pose.x_m, pose.y_m, pose.bearing_deg, what_is_at(wall.center), wall.center.x, wall.center.y,
                   wall.cell.column, wall.cell.row, settings_.world_file, reported);
    }

    // "the wall", or "obstacle NAME" when the cell is one of the boxes the map does not have.
    std::string what_is_at(const diddy::map::WorldPoint& point) const {
        if (obstacles_ && settings_.map->occupancy_at(point) != diddy::map::Occupancy::occupied) {
            for (const auto& box : obstacles_->boxes()) {
                if (point.x > box.x_min - settings_.map->resolution() && point.x < box.x_max + settings_.map->resolution() &&
                    point.y > box.y_min - settings_.map->resolution() && point.y < box.y_max + settings_.map->resolution()) {
                    return "obstacle " + box.name;
                }
            }
        }
        return "the wall";
    }

    void report_deadman(std::size_t robot) {
        const uint64_t trips = stepper_.deadman_trips(robot);
        if (trips == reported_[robot].deadman_trips) return;
        reported_[robot].deadman_trips = trips;
        const std::string problem = fmt::format("deadman: no {} for {} ms of sim time: motors off until the next, as "
                                                "the robot's motor board would",
                                                channels_[robot].engine_power, settings_.deadman_ms);
        if (diddy::worth_logging(trips)) {
            log().warn("{} ({} so far): are the pathfinder and the robot component running?", problem, trips);
        }
        context().report_problem(problem);
        problem_shown_ = true;
        problem_of_ = robot;  // its power ends it
    }

    // The obstacles the simulator before the reload had, where this one's map has room for them.
    void restore_obstacles(const std::vector<diddy::map::Box>& saved) {
        std::vector<diddy::map::Box> kept;
        for (const auto& box : saved) {
            if (auto problem = diddy::map::box_problem(*settings_.map, box)) {
                log().warn("obstacle {} of the simulator before the reload is left out: {}", box.name, *problem);
            } else {
                kept.push_back(box);
            }
        }
        obstacles_.emplace(settings_.map, std::move(kept));
        stepper_.set_world(obstacles_->world());
    }

    // A box put in the world or taken away: the robot meets it from the next step on. Answered
    // on DIDDY_SIM_WORLD, accepted or not, with the same request_id.
    void on_obstacle(const diddy::sim_obstacle_t& request) {
        diddy::simulator::ObstacleOutcome outcome;
        if (!obstacles_) {
            outcome = {false, "the simulator has no map, so nothing to put an obstacle on; set [simulator] map "
                              "(maps/arena.yaml is the empty arena) and reload it"};
        } else if (request.action == diddy::sim_obstacle_t::ADD) {
            std::vector<diddy::simulator::ObstacleWorld::PlacedRobot> robots;
            for (std::size_t i = 0; i < stepper_.robot_count(); ++i) {
                const auto& pose = stepper_.robot(i).pose();
                robots.push_back({stepper_.robot_name(i), {pose.x_m, pose.y_m, pose.bearing_deg}});
            }
            outcome = obstacles_->add({request.name, request.x_min, request.y_min, request.x_max, request.y_max},
                                      settings_.footprint, robots);
        } else if (request.action == diddy::sim_obstacle_t::REMOVE) {
            outcome = obstacles_->remove(request.name);
        } else if (request.action == diddy::sim_obstacle_t::CLEAR) {
            outcome = obstacles_->clear();
        } else {
            outcome = {false, fmt::format("unknown action {} (ADD 1, REMOVE 2, CLEAR 3)", static_cast<int>(request.action))};
        }
        if (outcome.accepted) {
            stepper_.set_world(obstacles_->world());
            log().info("{}", outcome.message);
        }
        publish_world(request.request_id, outcome);
    }

    void publish_world(int64_t request_id, const diddy::simulator::ObstacleOutcome& outcome) {
        diddy::sim_world_t world;
        world.utime = context().clock().now_utime();
        world.map = settings_.world_file;
        world.request_id = request_id;
        world.accepted = outcome.accepted;
        world.message = outcome.message;
        if (obstacles_) {
            for (const auto& box : obstacles_->boxes()) {
                diddy::sim_box_t entry;
                entry.name = box.name;
                entry.x_min = box.x_min;
                entry.y_min = box.y_min;
                entry.x_max = box.x_max;
                entry.y_max = box.y_max;
                world.obstacles.push_back(entry);
            }
        }
        world.n_obstacles = static_cast<int32_t>(world.obstacles.size());
        context().publish(diddy::channel::sim_world, world);
    }

    void on_engine_power(std::size_t robot, const diddy::engine_power_t& power) {
        const auto outcome = stepper_.on_engine_power(robot, power.utime, power.left, power.right);
        if (outcome.clamped && diddy::worth_logging(stepper_.clamped_powers())) {
            log().warn("engine power ({}, {}) at utime {} is outside -100..100: clamped; {} clamped so far", power.left,
                       power.right, power.utime, stepper_.clamped_powers());
        }
        if (outcome.adopted && problem_shown_ && (!problem_of_ || *problem_of_ == robot)) {
            context().report_problem("");
            problem_shown_ = false;
        }
    }

    // The channels whose power the step waits for: DIDDY_ENGINE_POWER, or the robots' that are late.
    std::string awaited_power_channels() const {
        std::string channels;
        for (std::size_t i = 0; i < channels_.size(); ++i) {
            if (stepper_.awaiting_power_of(i)) channels += (channels.empty() ? "" : ", ") + channels_[i].engine_power;
        }
        return channels;
    }

    void poll() {
        const auto awaited = stepper_.awaited_utime();
        const std::string late = awaited_power_channels();  // before poll() ends the wait
        const bool awaiting_power = stepper_.awaiting_power();
        const uint64_t timeouts_before = stepper_.lockstep_timeouts();
        stepper_.poll();
        const uint64_t timeouts = stepper_.lockstep_timeouts();
        if (timeouts == timeouts_before || !diddy::worth_logging(timeouts)) {
            return;
        }
        const std::string problem =
            awaiting_power
                ? fmt::format("lockstep: no {} with utime {} within {} ms; stepped with the previous power ({} "
                              "timeouts so far): is the robot component running?",
                              late, awaited.value_or(0), settings_.lockstep_timeout_ms, timeouts)
                : fmt::format("lockstep: the host's components were still handling the step at utime {} after {} ms; "
                              "stepped on ({} timeouts so far): a handler that slow makes the run depend on timing; "
                              "raise lockstep_timeout_ms in [{}] if it must be",
                              awaited.value_or(0), settings_.lockstep_timeout_ms, timeouts, config().section());
        log().warn("{}", problem);
        context().report_problem(problem);
        problem_shown_ = true;
        problem_of_.reset();  // any power that steps on ends it
    }

    void write_latency_report(const diddy::simulator::LatencySummary& latency) {
        // Written beside and renamed into place, so a reader never sees half a report.
        const std::string partial = settings_.latency_report_path + ".partial";
        std::ofstream file(partial, std::ios::trunc);
        file << diddy::simulator::latency_report_json(latency, stepper_.lockstep_timeouts(), stepper_.clamped_powers());
        file.close();
        if (file && std::rename(partial.c_str(), settings_.latency_report_path.c_str()) != 0) {
            file.setstate(std::ios::failbit);
        }
        if (!file) {
            log().error("cannot write the latency report to {}: {}; check latency_report_path in [{}]",
                        settings_.latency_report_path, std::strerror(errno), config().section());
        } else {
            log().info("latency report written to {}", settings_.latency_report_path);
        }
    }

    const diddy::simulator::SimulatorSettings settings_;
    std::vector<diddy::simulator::SimulatedUltraBorg> ultraborgs_;  // per robot of the stepper
    diddy::simulator::RobotBodies others_;                          // other_robots()'s, reused
    Stepper stepper_;
    std::vector<RobotChannels> channels_;  // per robot of the stepper
    struct Reported {
        int64_t contacts = 0;
        uint64_t deadman_trips = 0;
    };
    std::vector<Reported> reported_;  // per robot: what the log has said
    bool started_before_ = false;
    bool problem_shown_ = false;
    std::optional<std::size_t> problem_of_;  // the robot whose deadman the problem tells of
    std::string clock_sender_;  // sim_clock_t.sender
    // The map's obstacles, with a map: from config, then as placed and taken away (kept across a reload).
    std::optional<diddy::simulator::ObstacleWorld> obstacles_;
};

}  // namespace

DIDDY_REGISTER_COMPONENT(Simulator, "simulator", "1.0.0")
