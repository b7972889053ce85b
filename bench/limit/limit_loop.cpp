#include "limit_loop.hpp"

#include "acceleration.hpp"
#include "engine_power_for.hpp"
#include "field_bearing.hpp"
#include "pathfinder.hpp"
#include "physical_state_message.hpp"
#include "raw_sample_messages.hpp"
#include "settings_from_config.hpp"
#include "stepper.hpp"

#include <diddy/config.hpp>
#include <diddy/engine_power_t.hpp>
#include <diddy/load_names.hpp>
#include <diddy/measurement_message.hpp>
#include <diddy/physical_state_t.hpp>

#include <toml++/toml.h>

#include <chrono>
#include <cmath>
#include <deque>
#include <optional>
#include <stdexcept>

namespace diddy::limit {

namespace {

using Clock = std::chrono::steady_clock;

// Each sensor component's measurements as it numbers them (SensorComponent): its instance
// name, +1 each, in a session of its own.
struct SensorNumbering {
    std::string sensor;
    int64_t session = 0;
    int64_t last_seq = 0;
};

class LimitLoop {
public:
    explicit LimitLoop(const LimitSettings& settings)
        : settings_(settings),
          stepper_(settings.simulator, simulator::TimeMode::lockstep,
                   [this](const simulator::StepOutput& step) { published_.push_back(step); }),
          pathfinder_(settings.pathfinder.logic) {
        stepper_.set_settle([this](int64_t utime) { settle_due_ = utime; });
    }

    LimitRun run(bool record_steps) {
        LimitRun run;
        const int64_t max_steps =
            static_cast<int64_t>(std::ceil(settings_.max_sim_seconds / settings_.simulator.step_s()));
        if (record_steps) run.step_ns.reserve(static_cast<std::size_t>(max_steps) + 1);
        // As diddy-ctl goto: the pathfinder takes the route before the first step (the bus run
        // sends it to a robot already standing there; see bench/README.md).
        pathfinder_.on_command({pathfinder::route_action::go_to, settings_.destination_x, settings_.destination_y, 1});
        next_check_utime_ = settings_.simulator.start_utime;
        const auto started = Clock::now();
        stepper_.start();
        while (!published_.empty() && !arrival_ && run.steps < max_steps) {
            const auto step_started = record_steps ? Clock::now() : Clock::time_point{};
            step(published_.front());
            published_.pop_front();
            ++run.steps;
            if (record_steps) run.step_ns.push_back(std::chrono::duration<double, std::nano>(Clock::now() - step_started).count());
        }
        run.wall_s = std::chrono::duration<double>(Clock::now() - started).count();
        run.stepped_s = static_cast<double>(run.steps) * settings_.simulator.step_s();
        if (arrival_ && first_state_utime_) {
            run.arrived = true;
            run.sim_s = static_cast<double>(arrival_->utime - *first_state_utime_) / 1e6;
            run.estimate_x = arrival_->x;
            run.estimate_y = arrival_->y;
            run.truth_x = truth_at_arrival_.x_m;
            run.truth_y = truth_at_arrival_.y_m;
        }
        return run;
    }

private:
    // One step's messages, in the order the simulator publishes them (its clock, the raw
    // samples, the ground truth; the battery has no subscriber here), then the settle.
    void step(const simulator::StepOutput& output) {
        now_utime_ = output.utime;  // DIDDY_CLOCK: the host's sim time
        truth_ = output.pose;
        check_sensors_due();
        for (std::size_t i = 0; i < output.magnetic_fields_ut.size(); ++i) {
            if (const auto raw = simulator::raw_magnetometer_message(output, i, settings_.simulator)) {
                on_raw_magnetometer(*raw);
            }
        }
        if (const auto raw = simulator::raw_accelerometer_message(output)) on_raw_accelerometer(*raw);
        if (settle_due_ == output.utime) {
            settle_due_.reset();
            stepper_.on_settled(output.utime);  // may publish the next step
        }
    }

    // The magnetometer component, uncalibrated, declination 0 (its defaults).
    void on_raw_magnetometer(const raw_magnetometer_t& raw) {
        const auto bearing = magnetometer::field_bearing_deg(magnetometer_calibration_, raw.field_ut[0], raw.field_ut[1]);
        if (!bearing) return;  // the component rejects it
        on_measurement(measurement_message(raw.utime, magnetometer_.sensor, ++magnetometer_.last_seq,
                                           magnetometer_.session, true, {{load::bearing, *bearing}}));
    }

    void on_raw_accelerometer(const raw_accelerometer_t& raw) {
        const auto acceleration = accelerometer::acceleration_of(raw.accel_mps2, accelerometer_settings_);
        if (!acceleration) return;
        on_measurement(measurement_message(raw.utime, accelerometer_.sensor, ++accelerometer_.last_seq,
                                           accelerometer_.session, true,
                                           {{load::x, acceleration->x},
                                            {load::y, acceleration->y},
                                            {load::z, acceleration->z},
                                            {load::breaking, acceleration->breaking}}));
    }

    // The pathfinder component, direct source.
    void on_measurement(const measurement_t& message) {
        pathfinder_.follow_clock(now_utime_);
        const auto outcome = pathfinder_.on_measurement(pathfinder::reading_of(message), now_utime_);
        for (const pathfinder::ProcessedGroup& processed : outcome.processed) {
            if (!pathfinder_.sensors_stale()) on_physical_state(pathfinder::physical_state_message(processed.state, pathfinder_));
        }
    }

    void check_sensors_due() {
        while (now_utime_ >= next_check_utime_) {
            next_check_utime_ += settings_.pathfinder.stale_check_period_ms * 1000;
            pathfinder_.follow_clock(now_utime_);
            pathfinder_.check_sensors(now_utime_);
            if (pathfinder_.sensors_stale()) {
                on_physical_state(pathfinder::physical_state_message(pathfinder_.stopped_state(now_utime_), pathfinder_));
            }
        }
    }

    // DIDDY_PHYSICAL_STATE: the robot component, and the benchmark's watch of the route.
    void on_physical_state(const physical_state_t& state) {
        watch(state);
        const auto scaled = robot::engine_power_for(state.movement_state, robot::default_power_percent, 100.0);
        engine_power_t power;
        power.utime = state.utime;
        power.left = scaled.left;
        power.right = scaled.right;
        on_engine_power(power);
    }

    // DIDDY_ENGINE_POWER: the pathfinder's motor model, and the simulator.
    void on_engine_power(const engine_power_t& power) {
        pathfinder_.follow_clock(now_utime_);
        pathfinder_.on_engine_power(power.utime, {static_cast<double>(power.left), static_cast<double>(power.right)},
                                    now_utime_);
        stepper_.on_engine_power(power.utime, power.left, power.right);
    }

    // As the benchmark's RouteWatch: the route taken (a destination seen), then over.
    void watch(const physical_state_t& state) {
        if (!first_state_utime_) first_state_utime_ = state.utime;
        if (state.has_destination) {
            taken_ = true;
        } else if (taken_ && !arrival_ && state.movement_state == physical_state_t::STOPPED &&
                   std::abs(state.velocity) < 1e-3) {
            arrival_ = state;
            truth_at_arrival_ = truth_;
        }
    }

    const LimitSettings& settings_;
    std::deque<simulator::StepOutput> published_;
    simulator::Stepper stepper_;
    pathfinder::Pathfinder pathfinder_;
    const calibration::MagnetometerCalibration magnetometer_calibration_{};
    const accelerometer::AccelerometerSettings accelerometer_settings_{};
    SensorNumbering magnetometer_{"magnetometer", 1, 0};
    SensorNumbering accelerometer_{"accelerometer", 2, 0};
    std::optional<int64_t> settle_due_;
    int64_t now_utime_ = 0;
    int64_t next_check_utime_ = 0;
    simulator::Pose truth_;
    simulator::Pose truth_at_arrival_;
    std::optional<int64_t> first_state_utime_;
    bool taken_ = false;
    std::optional<physical_state_t> arrival_;
};

}  // namespace

LimitSettings limit_settings_from_file(const std::filesystem::path& config) {
    toml::table file;
    try {
        file = toml::parse_file(config.string());
    } catch (const toml::parse_error& error) {
        throw std::invalid_argument("cannot read " + config.string() + ": " + std::string(error.description()));
    }
    for (const char* fixed : {"magnetometer", "accelerometer", "robot"}) {
        if (file.contains(fixed)) {
            throw std::invalid_argument(config.string() + " has a [" + std::string(fixed) +
                                        "] table: the limit runs that component at its defaults");
        }
    }
    const auto table_of = [&](const char* name) {
        const toml::table* table = file[name].as_table();
        return table ? *table : toml::table{};
    };
    LimitSettings settings;
    settings.simulator = simulator::settings_from_config(diddy::Config("simulator", table_of("simulator")));
    if (settings.simulator.rate != 0.0) {
        throw std::invalid_argument(config.string() + ": [simulator] rate is not 0: the limit is a lockstep run");
    }
    toml::table pathfinder = table_of("pathfinder");
    pathfinder.insert_or_assign("source", "direct");
    pathfinder.erase("database");
    settings.pathfinder = pathfinder::settings_from_config(diddy::Config("pathfinder", pathfinder));
    return settings;
}

LimitRun run_limit(const LimitSettings& settings, bool record_steps) {
    return LimitLoop(settings).run(record_steps);
}

}  // namespace diddy::limit
