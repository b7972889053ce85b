#include "boards/picoborg_rev.hpp"

namespace diddy::hw {
namespace {

constexpr uint8_t reset_epo_command = 10;
constexpr uint8_t get_epo = 11;
constexpr uint8_t set_epo_ignore_command = 12;
constexpr uint8_t get_drive_fault = 14;

}  // namespace

IoResult PicoBorgRev::reset_epo() {
    const uint8_t bytes[2] = {reset_epo_command, 0};
    return send(bytes, "reset the EPO");
}

IoResult PicoBorgRev::read_epo(bool& tripped) {
    std::vector<uint8_t> reply;
    if (auto failed = query(get_epo, reply, "read the EPO")) return failed;
    tripped = reply[1] != 0;
    return std::nullopt;
}

IoResult PicoBorgRev::set_epo_ignore(bool ignore) {
    const uint8_t bytes[2] = {set_epo_ignore_command, static_cast<uint8_t>(ignore ? 1 : 0)};
    return send(bytes, "set EPO ignore");
}

IoResult PicoBorgRev::read_drive_fault(bool& fault) {
    std::vector<uint8_t> reply;
    if (auto failed = query(get_drive_fault, reply, "read the drive fault")) return failed;
    fault = reply[1] != 0;
    return std::nullopt;
}

}  // namespace diddy::hw
