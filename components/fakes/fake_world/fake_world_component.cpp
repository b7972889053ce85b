// fake_world: a DiddyBorg made of fakes, for trying the robot profile without a robot and for
// the drivers' end-to-end tests. It makes the fake I2C bus `bus` in its host, with the
// XLoBorg's chips, one motor board and an UltraBorg on it (hardware/fakes/), and every step_ms
// of the wall clock moves the simulator's true robot with what the board drives and writes the
// motion into the chips (the UltraBorg's modules see nothing until something sets their echo). Load it into the same host as the drivers, whose bus = "fake:robot".
// It publishes the true pose (DIDDY_GROUND_TRUTH) and the board's outputs (DIDDY_FAKE_MOTORS).
//
// Config: [fake_world] in docs/configuration.md (every key optional).

#include "fake_world.hpp"
#include "settings_from_config.hpp"

#include "fakes/fake_bus_registry.hpp"

#include <diddy/channels.hpp>
#include <diddy/fake_motors_t.hpp>
#include <diddy/ground_truth_t.hpp>
#include <diddy/register_component.hpp>

#include <fmt/format.h>

namespace {

using diddy::fakes::FakeWorld;
using diddy::fakes::FakeWorldSettings;

diddy::hw::MotorWiring wiring(const diddy::Config& config, const char* key, const char* fallback) {
    return *diddy::hw::parse_wiring(config.get_choice(key, fallback, {"left", "right", "-left", "-right"}));
}

Eigen::Vector3d vector(const std::array<double, 3>& v) { return {v[0], v[1], v[2]}; }

FakeWorldSettings settings_from(const diddy::Config& config) {
    using diddy::above;
    using diddy::at_least;
    using diddy::between;
    FakeWorldSettings settings;
    settings.bus = config.get<std::string>("bus", settings.bus);
    if (!settings.bus.starts_with("fake:") || settings.bus.size() == 5) {
        throw diddy::ConfigError("config [" + config.section() + "] bus = \"" + settings.bus +
                                 "\": a fake bus is named \"fake:\" and a name, e.g. \"fake:robot\"; fix the value in "
                                 "the host's config file");
    }
    settings.board = config.get_choice("board", "thunderborg", {"thunderborg", "picoborg_rev"});
    settings.motor1 = wiring(config, "motor1", "right");
    settings.motor2 = wiring(config, "motor2", "-left");
    settings.pwm_at_top_speed = config.get<double>("pwm_at_top_speed", 0.5, diddy::Range{0.0, 1.0, false, true});
    auto& robot = settings.robot;
    robot.start.x_m = config.get<double>("start_x", 1.0);
    robot.start.y_m = config.get<double>("start_y", 1.0);
    robot.start.bearing_deg = config.get<double>("start_bearing_deg", 90.0, diddy::Range{0.0, 360.0, true, false});
    robot.dynamics.acceleration_mps2 = config.get<double>("acceleration_mps2", 0.01, above(0.0));
    robot.dynamics.braking_mps2 = config.get<double>("braking_mps2", 0.04, above(0.0));
    robot.dynamics.top_speed_mps = config.get<double>("top_speed_mps", 0.08, above(0.0));
    robot.dynamics.rotation_dps = config.get<double>("rotation_dps", 23.0, above(0.0));
    robot.dynamics.track_width_m = config.get<double>("track_width_m", 0.2, above(0.0));
    robot.step_ms = config.get<int64_t>("step_ms", 10, between(1, 1000));
    robot.sensor_rate_hz = 1000.0 / static_cast<double>(robot.step_ms);  // the chips convert at their own rate
    robot.earth_field_ut = vector(config.get_array<3>("earth_field_ut", {0.0, 13.5, -50.0}));
    settings.hard_iron_ut = vector(config.get_array<3>("hard_iron_ut", {0.0, 0.0, 0.0}));
    robot.magnetometers = {"fake_mag3110"};
    robot.accelerometer.stddev = config.get<double>("accel_noise_mps2", 0.0, at_least(0.0));
    robot.magnetometer.stddev = config.get<double>("mag_noise_ut", 0.0, at_least(0.0));
    robot.seed = static_cast<uint64_t>(config.get<int64_t>("seed", 1, at_least(0)));
    robot.battery_volts = config.get<double>("battery_volts", 12.0, between(0.0, 36.3));
    robot.battery_drain_v_per_s = config.get<double>("battery_drain_v_per_s", 0.0);
    robot.temperature_c = config.get<double>("temperature_c", 20.0, between(-40.0, 85.0));
    // A map with its walls and obstacles, and the UltraBorg's modules that see them: the
    // simulator's keys, so that the robot's drivers meet what the simulator's robot meets.
    diddy::simulator::world_from_config(config, robot);
    return settings;
}

class FakeWorldComponent final : public diddy::Component {
public:
    explicit FakeWorldComponent(diddy::Context& context)
        : Component(context), settings_(settings_from(config())) {
        // Made at install, before any component starts: a driver in the same host finds the
        // bus in its on_start whatever the order of the load list.
        world_.emplace(diddy::hw::fakes::make_or_find_fake_bus(settings_.bus), settings_);
    }

    diddy::Result on_start() override {
        context().every_wall_clock(std::chrono::milliseconds(settings_.robot.step_ms), [this] { step(); });
        return diddy::Result::success(fmt::format("{} with a {}, an XLoBorg and an UltraBorg; the robot at ({:.2f}, {:.2f}) facing {:.1f}",
                                                  settings_.bus, world_->board_name(), settings_.robot.start.x_m,
                                                  settings_.robot.start.y_m, settings_.robot.start.bearing_deg));
    }

private:
    void step() {
        const int64_t now = context().clock().now_utime();
        const auto step = world_->step(now);
        diddy::ground_truth_t truth;
        truth.utime = now;
        truth.x = step.output.pose.x_m;
        truth.y = step.output.pose.y_m;
        truth.bearing_deg = step.output.pose.bearing_deg;
        truth.velocity = step.output.pose.velocity_mps;
        truth.angular_velocity_dps = step.output.pose.angular_velocity_dps;
        truth.in_contact = world_->robot().contact().has_value();
        truth.contacts = world_->robot().contacts();
        context().publish(context().channel(diddy::channel::ground_truth), truth);
        diddy::fake_motors_t motors;
        motors.utime = now;
        motors.board = world_->board_name();
        motors.motor1 = step.motor1;
        motors.motor2 = step.motor2;
        motors.failsafe_on = world_->failsafe_enabled();
        motors.failsafe_trips = world_->failsafe_trips();
        context().publish(context().channel(diddy::channel::fake_motors), motors);
    }

    const FakeWorldSettings settings_;
    std::optional<FakeWorld> world_;
};

}  // namespace

DIDDY_REGISTER_COMPONENT(FakeWorldComponent, "fake_world", "1.0.0")
