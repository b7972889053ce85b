#include "simulator_settings.hpp"

#include <algorithm>
#include <cmath>

namespace diddy::simulator {

int64_t SimulatorSettings::steps_per_sample() const {
    return std::max<int64_t>(1, std::llround(1000.0 / sensor_rate_hz / static_cast<double>(step_ms)));
}

int64_t SimulatorSettings::steps_per_battery() const {
    return std::max<int64_t>(1, std::llround(1000.0 / static_cast<double>(step_ms)));
}

}  // namespace diddy::simulator
