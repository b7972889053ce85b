#include "fused_estimator.hpp"

#include "angles.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace diddy::pathfinder {
namespace {

constexpr double kPi = std::numbers::pi;

// The longest step the prediction integrates in one go: the simulator's and the sensors' 10 ms.
constexpr double kMaxStepS = 0.01;
// After a gap longer than this (a silence, a stalled host) the prediction is not worth more
// steps: the motor model has long reached its target.
constexpr int kMaxSteps = 1000;
// How sure the zero-velocity update is that a robot told to stand, and standing, does not move.
constexpr double kStandingSd = 0.0005;

}  // namespace

FusedEstimator::FusedEstimator(const StartPose& start, const FusedSettings& settings)
    : settings_(settings), motor_(settings.motor) {
    x_[px] = start.x;
    x_[py] = start.y;
    x_[bearing] = wrap_bearing_rad(radians(start.bearing_deg));
    x_[scale] = 1.0;
    reset_covariance();
}

void FusedEstimator::reset_covariance() {
    p_.setZero();
    const double position = settings_.start_position_sd_m * settings_.start_position_sd_m;
    p_(px, px) = position;
    p_(py, py) = position;
    p_(bearing, bearing) = kPi * kPi;  // until the first bearing
    p_(speed, speed) = 1e-6;
    p_(accel, accel) = 1e-6;
    p_(bias, bias) = settings_.accel_bias_sd_mps2 * settings_.accel_bias_sd_mps2;
    p_(scale, scale) = settings_.speed_scale_sd * settings_.speed_scale_sd;
    const double field = settings_.motor_field_sd_ut / settings_.horizontal_field_ut;
    for (int i : {left_field_x, left_field_y, right_field_x, right_field_y}) p_(i, i) = field * field;
}

void FusedEstimator::apply(const Sample& group, const CommandedPower& power) {
    power_ = power;
    if (last_utime_ && group.utime > *last_utime_) {
        predict(static_cast<double>(group.utime - *last_utime_) / 1e6, power);
    }
    if (!last_utime_ || group.utime > *last_utime_) last_utime_ = group.utime;
    if (group.bearing_deg) update_bearing(*group.bearing_deg);
    // Where the model's speed closes on its target, its acceleration is a lag the true motors do
    // not have (they hold the acceleration up to the target): a sample there says nothing the
    // model could be corrected by. Standing, it says what the bias is.
    if (group.acceleration_x_mps2 && accel_comparable_) update_acceleration(*group.acceleration_x_mps2);
    if (stands(group, power)) {
        update_zero_velocity();
        ++zero_velocity_updates_;
    }
}

void FusedEstimator::predict(double dt_s, const CommandedPower& power) {
    if (dt_s <= 0.0) return;
    const int steps = std::clamp(static_cast<int>(std::ceil(dt_s / kMaxStepS)), 1, kMaxSteps);
    const double h = dt_s / steps;
    const MotorTargets targets = motor_.targets(power);
    const double turn_rate = radians(targets.turn_rate_dps);
    const bool told_to_drive = targets.speed_mps != 0.0;
    for (int step = 0; step < steps; ++step) {
        const double v = x_[speed];
        const double a = x_[accel];
        const double mid_bearing = x_[bearing] + turn_rate * h / 2.0;
        const double distance = (v + a * h / 2.0) * h;
        const double sin_b = std::sin(mid_bearing);
        const double cos_b = std::cos(mid_bearing);
        const ModelAcceleration model = motor_.acceleration(v, x_[scale] * targets.speed_mps);

        Matrix f = Matrix::Identity();
        f(px, bearing) = distance * cos_b;
        f(py, bearing) = -distance * sin_b;
        f(px, speed) = h * sin_b;
        f(py, speed) = h * cos_b;
        f(px, accel) = h * h / 2.0 * sin_b;
        f(py, accel) = h * h / 2.0 * cos_b;
        f(speed, accel) = h;
        // The acceleration is the model's anew each step: it keeps nothing of the last one.
        f(accel, accel) = 0.0;
        f(accel, speed) = model.per_speed;
        f(accel, scale) = model.near_target ? targets.speed_mps / settings_.motor.time_constant_s : 0.0;

        x_[px] += distance * sin_b;
        x_[py] += distance * cos_b;
        x_[bearing] = wrap_bearing_rad(x_[bearing] + turn_rate * h);
        x_[speed] = v + a * h;
        x_[accel] = model.mps2;
        accel_comparable_ = !model.near_target || (targets.speed_mps == 0.0 && std::abs(x_[speed]) <= settings_.still_speed_mps);

        Matrix q = Matrix::Zero();
        q(accel, accel) = settings_.model_acceleration_sd_mps2 * settings_.model_acceleration_sd_mps2;
        const double turn_sd = radians(settings_.turn_rate_sd_dps) + settings_.turn_rate_sd_share * std::abs(turn_rate);
        q(bearing, bearing) = turn_sd * turn_sd * h;
        q(bias, bias) = settings_.accel_bias_drift_mps2 * settings_.accel_bias_drift_mps2 * h;
        if (told_to_drive || std::abs(v) > settings_.still_speed_mps) {
            q(px, px) = settings_.slip_sd_m * settings_.slip_sd_m * h;
            q(py, py) = q(px, px);
        }
        p_ = f * p_ * f.transpose() + q;
    }
}

double FusedEstimator::innovation_variance(const Eigen::Matrix<double, 1, kStates>& h, double variance) const {
    return (h * p_ * h.transpose())(0, 0) + variance;
}

void FusedEstimator::update(const Eigen::Matrix<double, 1, kStates>& h, double innovation, double variance) {
    const double s = innovation_variance(h, variance);
    const Vector k = p_ * h.transpose() / s;
    x_ += k * innovation;
    x_[bearing] = wrap_bearing_rad(x_[bearing]);
    // Joseph's form: the covariance stays symmetric and positive over a long run.
    const Matrix i_kh = Matrix::Identity() - k * h;
    p_ = i_kh * p_ * i_kh.transpose() + k * variance * k.transpose();
}

void FusedEstimator::update_bearing(double bearing_deg) {
    const double measured = wrap_bearing_rad(radians(bearing_deg));
    const double variance = radians(settings_.compass_noise_deg) * radians(settings_.compass_noise_deg);
    if (!bearing_known_) {
        // The start bearing was a guess: the first measurement is the bearing.
        x_[bearing] = measured;
        p_.row(bearing).setZero();
        p_.col(bearing).setZero();
        p_(bearing, bearing) = variance;
        bearing_known_ = true;
        return;
    }
    // The motors' field over H, in the body frame, and the bearing it turns the compass by.
    const double left = power_.left_percent / 100.0;
    const double right = power_.right_percent / 100.0;
    const double ux = x_[left_field_x] * left + x_[right_field_x] * right;
    const double uy = x_[left_field_y] * left + x_[right_field_y] * right;
    const double sin_b = std::sin(x_[bearing]);
    const double cos_b = std::cos(x_[bearing]);
    const double expected = x_[bearing] + uy * cos_b - ux * sin_b;
    Eigen::Matrix<double, 1, kStates> h = Eigen::Matrix<double, 1, kStates>::Zero();
    h(bearing) = 1.0 - uy * sin_b - ux * cos_b;
    h(left_field_x) = -sin_b * left;
    h(left_field_y) = cos_b * left;
    h(right_field_x) = -sin_b * right;
    h(right_field_y) = cos_b * right;
    update(h, wrap_turn_rad(measured - expected), variance);
}

void FusedEstimator::update_acceleration(double measured_mps2) {
    Eigen::Matrix<double, 1, kStates> h = Eigen::Matrix<double, 1, kStates>::Zero();
    h(accel) = 1.0;
    h(bias) = 1.0;
    update(h, measured_mps2 - (x_[accel] + x_[bias]), settings_.accel_noise_mps2 * settings_.accel_noise_mps2);
}

void FusedEstimator::update_zero_velocity() {
    Eigen::Matrix<double, 1, kStates> h = Eigen::Matrix<double, 1, kStates>::Zero();
    h(speed) = 1.0;
    update(h, -x_[speed], kStandingSd * kStandingSd);
    h.setZero();
    h(accel) = 1.0;
    update(h, -x_[accel], kStandingSd * kStandingSd);
}

bool FusedEstimator::update_range(double expected_m, const Eigen::Vector3d& per_pose, double measured_m, double sd_m,
                                  double gate_sd) {
    Eigen::Matrix<double, 1, kStates> h = Eigen::Matrix<double, 1, kStates>::Zero();
    h(px) = per_pose.x();
    h(py) = per_pose.y();
    h(bearing) = per_pose.z();
    const double variance = sd_m * sd_m;
    const double innovation = measured_m - expected_m;
    if (innovation * innovation > gate_sd * gate_sd * innovation_variance(h, variance)) return false;
    update(h, innovation, variance);
    return true;
}

void FusedEstimator::widen_position(double variance_m2) {
    p_(px, px) += variance_m2;
    p_(py, py) += variance_m2;
}

bool FusedEstimator::stands(const Sample& group, const CommandedPower& power) {
    // Told to drive, or still slowing down by the model: not standing, and the wait starts again.
    if (power.common_percent() != 0.0 || std::abs(x_[speed]) > settings_.still_speed_mps) {
        recent_accel_.clear();
        return false;
    }
    if (!group.acceleration_x_mps2) return false;  // says nothing either way
    recent_accel_.emplace_back(group.utime, *group.acceleration_x_mps2);
    while (recent_accel_.size() > 1 && recent_accel_[1].first <= group.utime - settings_.still_after_us) {
        recent_accel_.pop_front();
    }
    const auto [low, high] = std::minmax_element(recent_accel_.begin(), recent_accel_.end(),
                                                 [](const auto& a, const auto& b) { return a.second < b.second; });
    if (high->second - low->second >= settings_.still_spread_mps2) {
        // Something moves it (a push, a slope): the wait for a still window starts again now.
        recent_accel_.erase(recent_accel_.begin(), recent_accel_.end() - 1);
        return false;
    }
    if (group.utime - recent_accel_.front().first < settings_.still_after_us) return false;
    return true;
}

Estimate FusedEstimator::estimate() const {
    Estimate estimate;
    estimate.x = x_[px];
    estimate.y = x_[py];
    estimate.bearing_deg = wrap_bearing_deg(degrees(x_[bearing]));
    estimate.velocity_mps = x_[speed];
    estimate.acceleration_mps2 = x_[accel];
    Uncertainty uncertainty;
    uncertainty.xx_m2 = p_(px, px);
    uncertainty.xy_m2 = p_(px, py);
    uncertainty.yy_m2 = p_(py, py);
    uncertainty.bearing_sd_deg = degrees(std::sqrt(std::max(0.0, p_(bearing, bearing))));
    uncertainty.velocity_sd_mps = std::sqrt(std::max(0.0, p_(speed, speed)));
    estimate.uncertainty = uncertainty;
    return estimate;
}

void FusedEstimator::restore(const Saved& saved, std::optional<int64_t> last_utime) {
    x_ = saved.state;
    x_[bearing] = wrap_bearing_rad(x_[bearing]);
    p_ = saved.covariance;
    bearing_known_ = saved.bearing_known;
    last_utime_ = last_utime;
    recent_accel_.clear();
}

void FusedEstimator::restore(const Estimate& estimate, std::optional<int64_t> last_utime) {
    x_.setZero();
    x_[px] = estimate.x;
    x_[py] = estimate.y;
    x_[bearing] = wrap_bearing_rad(radians(estimate.bearing_deg));
    x_[speed] = estimate.velocity_mps;
    x_[accel] = estimate.acceleration_mps2;
    x_[scale] = 1.0;
    reset_covariance();
    p_(bearing, bearing) = radians(settings_.compass_noise_deg) * radians(settings_.compass_noise_deg);
    bearing_known_ = true;
    last_utime_ = last_utime;
    recent_accel_.clear();
}

void FusedEstimator::forget_timing() {
    last_utime_.reset();
    recent_accel_.clear();
}

}  // namespace diddy::pathfinder
