#include "deadman.hpp"

namespace diddy::simulator {

void Deadman::power_arrived(int64_t sim_utime) {
    last_power_utime_ = sim_utime;
    tripped_ = false;
}

bool Deadman::expires(int64_t sim_utime) {
    if (!last_power_utime_ || tripped_ || sim_utime - *last_power_utime_ < timeout_us_) return false;
    tripped_ = true;
    ++trips_;
    return true;
}

}  // namespace diddy::simulator
