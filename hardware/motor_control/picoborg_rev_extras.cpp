#include "motor_control/picoborg_rev_extras.hpp"

namespace diddy::hw {

IoResult PicoBorgRevExtras::setup(DriverStatus& status) {
    if (auto failed = board_.set_epo_ignore(epo_ignore_)) return failed;
    if (auto failed = board_.reset_epo()) return failed;
    return check(status);
}

IoResult PicoBorgRevExtras::check(DriverStatus& status) {
    bool tripped = false;
    if (auto failed = board_.read_epo(tripped)) return failed;
    bool fault = false;
    if (auto failed = board_.read_drive_fault(fault)) return failed;
    std::string faults;
    if (tripped) faults = "EPO tripped: the motors stay off until it is reset (close the EPO loop, then reload the driver)";
    if (fault) faults += std::string(faults.empty() ? "" : ", ") + "drive fault";
    status.faults = faults;
    return std::nullopt;
}

}  // namespace diddy::hw
