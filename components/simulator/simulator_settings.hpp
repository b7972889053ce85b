#pragma once
// Everything the simulator is configured with, as plain values with the defaults of the
// thesis (settings_from_config.hpp reads them from the component's config table).

#include "battery_model.hpp"
#include "fault_schedule.hpp"
#include "kinematics.hpp"
#include "pose.hpp"
#include "sensor_noise.hpp"
#include "sensor_profile.hpp"
#include "ultrasonic_settings.hpp"

#include <diddy/motor_deadman.hpp>

#include "footprint.hpp"       // diddy::map's
#include "obstacles.hpp"
#include "occupancy_grid.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace diddy::simulator {

// One robot of the world ([[simulator.robots]]): its name (its channels end in /NAME), its start
// and its battery at the start (none: the world's battery_volts).
struct RobotStart {
    std::string name;
    Pose start;
    std::optional<double> battery_volts = std::nullopt;
};

struct SimulatorSettings {
    Pose start{1.0, 1.0, 90.0};               // start_x, start_y, start_bearing_deg
    DynamicsParameters dynamics;
    int64_t step_ms = 10;                     // one integration step
    double sensor_rate_hz = 100.0;
    Eigen::Vector3d earth_field_ut{0.0, 13.5, -50.0};  // [east, north, up]
    std::vector<std::string> magnetometers{"sim_mag"};  // their names, DIDDY_RAW_MAG's `sensor`
    NoiseParameters magnetometer;             // mag_noise_ut, mag_bias_ut, mag_dropout: each magnetometer's
    NoiseParameters accelerometer;            // accel_noise_mps2, accel_bias_mps2, accel_dropout
    SensorProfile sensors;                    // sensors = "clean" and the keys it sets the defaults of
    uint64_t seed = 1;
    double battery_volts = 12.0;              // at the first step
    double battery_drain_v_per_s = 0.0;       // from the first step on; negative charges
    // What the robot does to its battery besides: battery_motor_drain_v_per_s, the chargers of
    // `lanes`, charge_v_per_s, charger_reach_m and battery_full_volts (battery_model.hpp).
    BatteryLoad battery;
    std::string lanes_file;                   // `lanes`, as configured: "" = none
    std::vector<Fault> faults;                // [[simulator.fault]], in the file's order
    double temperature_c = 20.0;             // the chips': DIDDY_RAW_MAG's, and the accelerometer offset's drift
    int64_t start_utime = 1000000;            // sim time of the first step
    double rate = 1.0;                        // sim seconds per wall second; 0 = lockstep
    int64_t lockstep_timeout_ms = 100;
    int64_t lockstep_poll_ms = 2;
    int64_t deadman_ms = motor_deadman_ms;    // no engine power for this long of sim time: motors off
    std::string latency_report_path;          // "" = none
    // map: the world's walls (docs/maps.md), none by default (the empty arena of old); the
    // robot's footprint on it, footprint_length_m and footprint_width_m.
    std::shared_ptr<const map::OccupancyGrid> map;  // as loaded: the walls the robot's map also has
    std::vector<map::Box> obstacles;                // `obstacles`: boxes the robot's map does not have
    std::shared_ptr<const map::OccupancyGrid> world;  // what the robot meets: the map with the obstacles
    std::string world_file;                   // the map's YAML, as configured
    map::Footprint footprint{0.24, 0.20};
    UltrasonicSettings ultrasonic;            // [[simulator.ultrasonic]] and the ultrasonic_ keys: none by default
    // [[simulator.robots]]: the world's robots, each with the sensors above; none: one robot with
    // no name at `start`.
    std::vector<RobotStart> robots;

    int64_t step_us() const { return step_ms * 1000; }
    int64_t deadman_us() const { return deadman_ms * 1000; }
    double step_s() const { return static_cast<double>(step_ms) / 1000.0; }
    // Seconds of sim time from the first step to step `step_index`: the faults' clock. Exact
    // for whole milliseconds, so a fault at 20.0 s takes effect at step 2000 of 10 ms.
    double elapsed_s(int64_t step_index) const { return static_cast<double>(step_index * step_ms) / 1000.0; }
    // A sample every round(1000 / rate / step_ms) steps, at least every step.
    int64_t steps_per_sample() const;
    // The battery once a second of sim time.
    int64_t steps_per_battery() const;
};

}  // namespace diddy::simulator
