#include "run_draws.hpp"

#include "random_streams.hpp"
#include "simulator_settings.hpp"

#include <algorithm>
#include <cstdio>
#include <random>

namespace diddy::simulator {
namespace {

// Fresh distributions each time, as in sensor_noise.cpp: the generator alone is the state.
double standard_normal(std::mt19937_64& random) { return std::normal_distribution<double>(0.0, 1.0)(random); }

Eigen::Vector3d standard_normals(std::mt19937_64& random) {
    Eigen::Vector3d values;
    for (int axis = 0; axis < 3; ++axis) values[axis] = standard_normal(random);
    return values;
}

double random_sign(std::mt19937_64& random) {
    return std::uniform_int_distribution<int>(0, 1)(random) == 0 ? -1.0 : 1.0;
}

// A direction uniform on the sphere: three standard normals, normalised.
Eigen::Vector3d random_direction(std::mt19937_64& random) {
    const Eigen::Vector3d normals = standard_normals(random);
    const double length = normals.norm();
    return length > 0.0 ? Eigen::Vector3d(normals / length) : Eigen::Vector3d::UnitX();
}

// + 0.0 shows an undrawn -0.0 (0 times a negative draw) as 0.
std::string vector_text(const Eigen::Vector3d& v, const char* format) {
    char text[128];
    std::snprintf(text, sizeof text, format, v.x() + 0.0, v.y() + 0.0, v.z() + 0.0);
    return text;
}

}  // namespace

RunDraws draw_run(const SimulatorSettings& settings) {
    const SensorProfile& profile = settings.sensors;
    std::mt19937_64 random(run_draws_seed(settings.seed));
    RunDraws draws;

    // The order below is the stream's: append new draws at the end, never in between.
    draws.accel_zero_g_offset_mg = standard_normals(random).cwiseProduct(profile.accel_zero_g_offset_sd_mg);
    const double drift_mg = profile.accel_offset_tempco_mg_per_c * (settings.temperature_c - accel_offset_reference_c);
    for (int axis = 0; axis < 3; ++axis) {
        draws.accel_temperature_offset_mg[axis] = random_sign(random) * drift_mg;
    }

    const double roll = standard_normal(random) * profile.tilt_sd_deg;
    const double pitch = standard_normal(random) * profile.tilt_sd_deg;
    draws.tilt = profile.tilt.value_or(Tilt{roll, pitch});

    // Clamped at 0: a side does not drive backwards for a forward power (the config keeps the
    // standard deviation small enough that it does not happen).
    const double left = std::max(0.0, 1.0 + standard_normal(random) * profile.motor_speed_sd);
    const double right = std::max(0.0, 1.0 + standard_normal(random) * profile.motor_speed_sd);
    draws.speed_factors = profile.motor_speed_factors.value_or(SpeedFactors{left, right});

    const Eigen::Vector3d left_direction = random_direction(random);
    const Eigen::Vector3d right_direction = random_direction(random);
    draws.motor_field.left_ut = left_direction * profile.motor_field_ut;
    draws.motor_field.right_ut = right_direction * profile.motor_field_ut;

    // Last: their number follows the magnetometers listed.
    for (std::size_t i = 0; i < settings.magnetometers.size(); ++i) {
        const Eigen::Vector3d drawn = standard_normals(random) * profile.mag_hard_iron_sd_ut;
        draws.mag_hard_iron_ut.push_back(profile.mag_hard_iron_ut.value_or(drawn));
    }
    return draws;
}

std::string describe(const RunDraws& draws, const std::vector<std::string>& magnetometers) {
    std::string text = "this run: accelerometer zero-g offset " +
                       vector_text(draws.accel_offset_mg(), "(%.2f, %.2f, %.2f)") + " mg";
    char part[160];
    std::snprintf(part, sizeof part, ", tilt roll %.3f pitch %.3f deg", draws.tilt.roll_deg + 0.0,
                  draws.tilt.pitch_deg + 0.0);
    text += part;
    for (std::size_t i = 0; i < draws.mag_hard_iron_ut.size() && i < magnetometers.size(); ++i) {
        text += ", hard iron " + magnetometers[i] + " " +
                vector_text(draws.mag_hard_iron_ut[i], "(%.2f, %.2f, %.2f)") + " \u00b5T";
    }
    text += ", motor field at full power left " + vector_text(draws.motor_field.left_ut, "(%.3f, %.3f, %.3f)") +
            " right " + vector_text(draws.motor_field.right_ut, "(%.3f, %.3f, %.3f)") + " \u00b5T";
    std::snprintf(part, sizeof part, ", motor speed factors left %.4f right %.4f", draws.speed_factors.left,
                  draws.speed_factors.right);
    text += part;
    return text;
}

}  // namespace diddy::simulator
