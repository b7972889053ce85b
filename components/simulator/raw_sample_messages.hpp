#pragma once
// A step's raw samples as the simulator publishes them: DIDDY_RAW_MAG (one per magnetometer,
// named as configured) and DIDDY_RAW_ACCEL (as accelerometer_name). The component and the
// benchmark's in-process loop (bench/limit) build the messages here.

#include "simulated_robot.hpp"
#include "simulator_settings.hpp"

#include <diddy/raw_accelerometer_t.hpp>
#include <diddy/raw_magnetometer_t.hpp>

#include <cstddef>
#include <optional>

namespace diddy::simulator {

// The sample of magnetometer `index` (of settings.magnetometers); none when it was not due,
// dropped or silenced.
std::optional<raw_magnetometer_t> raw_magnetometer_message(const StepOutput& step, std::size_t index,
                                                           const SimulatorSettings& settings);
// None when no acceleration was due, or it was dropped or silenced.
std::optional<raw_accelerometer_t> raw_accelerometer_message(const StepOutput& step);

}  // namespace diddy::simulator
