#pragma once
// The simulator's scripted faults ([[simulator.fault]]), free of the bus: from a moment of
// simulated time on, a sensor goes silent, sticks at its last reading, reads with a bias or
// another noise, or recovers; the battery drains (or charges). What is in effect at a step is a
// function of the time since the first step alone, so a reloaded simulator needs nothing but
// its step count to carry on (and, for a stuck sensor, the reading it repeats).

#include <Eigen/Core>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace diddy::simulator {

// The sensors a fault names besides the magnetometers (which go by their configured names).
inline constexpr const char* accelerometer_name = "sim_accel";  // also DIDDY_RAW_ACCEL's `sensor`
inline constexpr const char* battery_name = "battery";

// The unit of a sensor's readings, a bias and a noise: "uT", "m/s^2" or "V".
const char* unit_of(const std::string& sensor);

enum class FaultKind { silent, stuck, bias, noise, recover, drain };

const char* to_string(FaultKind kind);
std::optional<FaultKind> fault_kind_from(const std::string& name);

struct Fault {
    double at_s = 0.0;    // simulated seconds after the first step
    std::string sensor;   // a magnetometer's name, accelerometer_name or battery_name
    FaultKind kind = FaultKind::silent;
    Eigen::Vector3d bias = Eigen::Vector3d::Zero();  // bias: added to the readings, in the sensor's unit
    double value = 0.0;   // noise: the standard deviation; drain: volts per second (negative charges)
};

// What the fault does, for the log line when it takes effect: "sim_mag goes silent".
std::string describe(const Fault& fault);

// What the faults so far leave of one sensor.
struct SensorCondition {
    bool silent = false;                  // publishes nothing
    bool stuck = false;                   // repeats its last reading
    std::optional<Eigen::Vector3d> bias;  // added to its readings (the latest bias fault's)
    std::optional<double> noise_stddev;   // instead of the configured one
};

class FaultSchedule {
public:
    FaultSchedule() = default;
    // Kept in at_s order; faults of the same at_s in the order given.
    explicit FaultSchedule(std::vector<Fault> faults);

    const std::vector<Fault>& faults() const { return faults_; }
    // How many faults have taken effect by elapsed_s (at_s at or before it).
    std::size_t count_by(double elapsed_s) const;

    // Every fault of `sensor` by elapsed_s, applied in order; recover clears them all.
    SensorCondition condition(const std::string& sensor, double elapsed_s) const;

    // The battery's voltage at elapsed_s: start_volts, changing at drain_v_per_s and from each
    // drain fault on at its rate (from a recover on at drain_v_per_s again), never below 0.
    double battery_volts(double elapsed_s, double start_volts, double drain_v_per_s) const;

private:
    std::vector<Fault> faults_;
};

}  // namespace diddy::simulator
