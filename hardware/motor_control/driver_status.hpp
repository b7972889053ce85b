#pragma once
// What a motor driver knows about its board, for DIDDY_HW_STATUS and diddy-ctl status.

#include <cstdint>
#include <optional>
#include <string>

namespace diddy::hw {

struct DriverStatus {
    bool connected = false;          // set up and answering
    uint8_t board_id = 0;            // GET_ID's answer (0x15 on both boards)
    bool failsafe_on = false;        // as last read back
    double motor1 = 0.0, motor2 = 0.0;  // the outputs sent, -1..1
    bool deadman_tripped = false;    // the motors are off for want of DIDDY_ENGINE_POWER
    int64_t deadman_trips = 0;
    int64_t io_errors = 0;
    int64_t recoveries = 0;          // set up again after errors
    int64_t board_resets = 0;        // found with its failsafe off: it reset (a brownout)
    std::string last_error;          // "" until the first
    int64_t last_error_utime = 0;
    std::optional<double> battery_volts;  // ThunderBorg
    std::string faults;              // "motor 1 drive fault", "EPO tripped", ... "" when none
};

}  // namespace diddy::hw
