#pragma once
// What the XLoBorg's magnetometer, an NXP MAG3110, does to the field it measures: its output
// counts are resolution_ut apart (0.1 µT) and it reads at most its full scale (±1000 µT), so a
// field beyond clamps. Its noise is the simulator's mag_noise_ut, its zero-flux offset the run's
// hard iron (run_draws.hpp). docs/simulator-sensors.md has the figures and their sources.

#include <Eigen/Core>

namespace diddy::simulator {

// The field on the chip's count grid: each axis clamped to ±range_ut (0: no clamp), then
// rounded to the nearest multiple of resolution_ut (0: none).
Eigen::Vector3d quantise_field_ut(const Eigen::Vector3d& field_ut, double resolution_ut, double range_ut);

}  // namespace diddy::simulator
