#include "pose.hpp"

#include <cmath>

namespace diddy::simulator {

double wrap_bearing_deg(double bearing_deg) {
    double wrapped = std::fmod(bearing_deg, 360.0);
    if (wrapped < 0.0) {
        wrapped += 360.0;
    }
    // -1e-17 + 360 rounds to 360, which is north again.
    return wrapped >= 360.0 ? 0.0 : wrapped;
}

}  // namespace diddy::simulator
