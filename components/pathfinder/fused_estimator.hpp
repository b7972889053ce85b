#pragma once
// The fused estimator, `estimator = "fused"` (the default): an extended Kalman filter over
//
//   position x, y (m) | bearing (rad, compass) | speed v (m/s, body x) | acceleration a (m/s^2)
//   | the accelerometer's x bias b (m/s^2) | speed scale s (the true speed / the motor model's)
//   | the motors' field at the compass: each side's at full power, body x and y, in units of the
//     horizontal field
//
// Why these: on a DiddyBorg the accelerometer's signal (0.01 m/s^2 while speeding up, 0 at
// cruise) is far below its zero-g offset and the chassis's tilt (tenths of m/s^2), so
// integrating it twice is metres of error. What the robot was told to do is a far better
// guide to its speed: the process model drives v after the commanded power (DIDDY_ENGINE_POWER)
// through the motor model, and turns the bearing at the calibrated rate. The accelerometer
// measures a + b: once b is known it corrects the speed while the robot speeds up or slows
// down, and with the speed scale it learns how far this robot's speed is from the calibrated
// one. The compass measures the bearing. When the robot is told not to drive (both sides off
// or opposite: standing or turning in place), the model says it has stopped and the measured
// acceleration is still, a zero-velocity update says v = 0 and a = 0, which is what teaches
// the filter b. The state's covariance is published (DIDDY_PHYSICAL_STATE) so the navigator
// and the user know how sure the position is.
//
// The motors bend the field the compass measures, in proportion to their current: a field
// D_left * left% + D_right * right% adds to the Earth's (H, a few tens of uT against H's 13.5)
// and turns the bearing by (u_y cos b - u_x sin b), u that field over H, a few degrees: enough to
// drive 20 cm beside the destination. The magnetometer's calibration takes it out only for the
// turn it was made with. The filter learns D: when the power changes the field jumps at once while
// the bearing, as the motor model knows, cannot, and the jump is the field's. With the robot
// standing (no current) the compass is the reference: calibrate it turning both ways
// (docs/calibration.md) so that it holds no motor field of its own.

#include "estimate.hpp"
#include "motor_model.hpp"
#include "sample.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <deque>
#include <optional>

namespace diddy::pathfinder {

struct FusedSettings {
    MotorModelSettings motor;
    // The measurements' noise, one standard deviation per sample.
    double accel_noise_mps2 = 0.0075;     // MMA8452Q at 100 Hz: 99 ug/sqrt(Hz) over 50 Hz, plus 1 mg steps
    double compass_noise_deg = 1.5;       // MAG3110: 0.25 uT rms and 0.1 uT steps over a 13.5 uT horizontal field, 1.1 deg
    // How wrong the start and the model may be.
    double start_position_sd_m = 0.01;
    double accel_bias_sd_mps2 = 0.3;      // zero-g offset and tilt before the first standstill
    double accel_bias_drift_mps2 = 0.0005;   // per sqrt(s): temperature
    double speed_scale_sd = 0.02;         // the calibrated speed is within this share of the true one
    double model_acceleration_sd_mps2 = 0.003;  // each step's acceleration against the model's
    double turn_rate_sd_dps = 1.0;        // the turn rate against the model's, per sqrt(s)
    double turn_rate_sd_share = 0.05;     // and this share of the commanded rate
    double slip_sd_m = 0.002;             // per sqrt(s) while driving: wheels slip, the floor is uneven
    // The motors' field: each side's at full power, per body axis, before it is learned.
    double motor_field_sd_ut = 0.5;
    double horizontal_field_ut = 13.5;    // the Earth's field in the horizontal plane (Trondheim: 13-15 uT)
    // The zero-velocity update.
    double still_speed_mps = 0.002;       // the model's speed below which the robot has stopped
    double still_spread_mps2 = 0.05;      // the measured x acceleration varies less than this ...
    int64_t still_after_us = 300'000;     // ... for this long
};

class FusedEstimator {
public:
    static constexpr int kStates = 11;
    using Vector = Eigen::Matrix<double, kStates, 1>;
    using Matrix = Eigen::Matrix<double, kStates, kStates>;
    enum Index { px = 0, py, bearing, speed, accel, bias, scale, left_field_x, left_field_y, right_field_x, right_field_y };

    FusedEstimator(const StartPose& start, const FusedSettings& settings);

    // Predicts to the group's utime with `power` (what the robot drove with since the group
    // before, and while the sensors sampled), then takes its bearing, then its acceleration,
    // then a zero-velocity update when the robot stands.
    void apply(const Sample& group, const CommandedPower& power);

    Estimate estimate() const;
    std::optional<int64_t> last_utime() const { return last_utime_; }
    const Vector& state() const { return x_; }
    const Matrix& covariance() const { return p_; }
    uint64_t zero_velocity_updates() const { return zero_velocity_updates_; }

    // The steps of apply, for the tests (hand-computed values).
    void predict(double dt_s, const CommandedPower& power);
    void update_bearing(double bearing_deg);  // measured under power() (the motors' field)
    void set_power(const CommandedPower& power) { power_ = power; }
    const CommandedPower& power() const { return power_; }
    void update_acceleration(double measured_mps2);
    void update_zero_velocity();
    // A range reading against what the map says it should be (map_localisation.hpp):
    // `per_pose` is d expected / d (x, y, bearing rad). Refused (false, nothing changed) when the
    // innovation is beyond `gate_sd` standard deviations.
    bool update_range(double expected_m, const Eigen::Vector3d& per_pose, double measured_m, double sd_m,
                      double gate_sd);
    bool bearing_known() const { return bearing_known_; }
    // The position is less certain than the filter believes (relocalise.hpp): adds `variance_m2`
    // to x's and y's variance, so that the gate lets readings in that it refused.
    void widen_position(double variance_m2);

    // Continues from a saved filter (a reload) or from an estimate alone (an older saved
    // state, a clock that went back): the covariance then starts again from the settings.
    struct Saved {
        Vector state;
        Matrix covariance;
        bool bearing_known = false;
    };
    Saved save() const { return {x_, p_, bearing_known_}; }
    void restore(const Saved& saved, std::optional<int64_t> last_utime);
    void restore(const Estimate& estimate, std::optional<int64_t> last_utime);
    // The clock went back (a new run): the next group starts the timing again.
    void forget_timing();

private:
    void update(const Eigen::Matrix<double, 1, kStates>& h, double innovation, double variance);
    double innovation_variance(const Eigen::Matrix<double, 1, kStates>& h, double variance) const;
    bool stands(const Sample& group, const CommandedPower& power);
    void reset_covariance();

    FusedSettings settings_;
    MotorModel motor_;
    Vector x_ = Vector::Zero();
    Matrix p_ = Matrix::Zero();
    CommandedPower power_;          // what the motors drive with now
    bool accel_comparable_ = true;  // the last prediction's acceleration can be compared with a sample
    bool bearing_known_ = false;    // the first bearing sets it; the start bearing is only a guess
    std::optional<int64_t> last_utime_;
    std::deque<std::pair<int64_t, double>> recent_accel_;  // the stillness window: (utime, x)
    uint64_t zero_velocity_updates_ = 0;
};

}  // namespace diddy::pathfinder
