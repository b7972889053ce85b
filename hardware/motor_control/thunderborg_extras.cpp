#include "motor_control/thunderborg_extras.hpp"

namespace diddy::hw {

IoResult ThunderBorgExtras::check(DriverStatus& status) {
    double volts = 0.0;
    if (auto failed = board_.read_battery_volts(volts)) return failed;
    status.battery_volts = volts;
    std::string faults;
    for (int motor = 1; motor <= 2; ++motor) {
        bool fault = false;
        if (auto failed = board_.read_drive_fault(motor, fault)) return failed;
        if (fault) faults += std::string(faults.empty() ? "" : ", ") + "motor " + std::to_string(motor) + " drive fault";
    }
    status.faults = faults;
    return std::nullopt;
}

}  // namespace diddy::hw
