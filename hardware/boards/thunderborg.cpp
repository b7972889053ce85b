#include "boards/thunderborg.hpp"

namespace diddy::hw {
namespace {

constexpr uint8_t get_drive_a_fault = 15;
constexpr uint8_t get_drive_b_fault = 16;
constexpr uint8_t get_battery_volts = 21;
constexpr double battery_full_scale_v = 36.3;
constexpr double analog_max = 0x3FF;

}  // namespace

double thunderborg_battery_volts(uint8_t high, uint8_t low) {
    return ((high << 8) + low) / analog_max * battery_full_scale_v;
}

IoResult ThunderBorg::read_battery_volts(double& volts) {
    std::vector<uint8_t> reply;
    if (auto failed = query(get_battery_volts, reply, "read the battery voltage")) return failed;
    volts = thunderborg_battery_volts(reply[1], reply[2]);
    return std::nullopt;
}

IoResult ThunderBorg::read_drive_fault(int motor, bool& fault) {
    std::vector<uint8_t> reply;
    if (auto failed = query(motor == 1 ? get_drive_a_fault : get_drive_b_fault, reply, "read a drive fault")) {
        return failed;
    }
    fault = reply[1] != 0;
    return std::nullopt;
}

}  // namespace diddy::hw
