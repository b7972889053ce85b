#include "boards/motor_board.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>

namespace diddy::hw {
namespace {

constexpr int query_attempts = 3;
constexpr uint8_t forward = 1;
constexpr uint8_t reverse = 2;

}  // namespace

int pwm_for(double power) {
    if (!std::isfinite(power)) return 0;
    return std::min(pwm_max, static_cast<int>(pwm_max * std::abs(power)));
}

MotorBoard::MotorBoard(I2cBus& bus, uint8_t address, const BoardCommands& commands)
    : bus_(bus), address_(address), commands_(commands),
      label_(std::string(commands.board) + " at " + hex_byte(address) + " on " + bus.name()) {}

IoResult MotorBoard::send(std::span<const uint8_t> bytes, const char* step) {
    if (const int error = bus_.write(address_, bytes)) return IoError{error, std::string(step) + " of the " + label_};
    return std::nullopt;
}

IoResult MotorBoard::query(uint8_t command, std::vector<uint8_t>& reply, const char* step) {
    reply.assign(commands_.reply_length, 0);
    IoResult last;
    for (int attempt = 0; attempt < query_attempts; ++attempt) {
        const uint8_t request[1] = {command};
        int error = bus_.write(address_, request);
        if (error == 0) error = bus_.read(address_, reply);
        if (error == 0 && reply[0] == command) return std::nullopt;
        last = error != 0 ? IoError{error, std::string(step) + " of the " + label_}
                          : IoError{EPROTO, std::string(step) + " of the " + label_ + ": the reply echoes " +
                                                hex_byte(reply[0]) + ", not the command " + hex_byte(command)};
    }
    return last;
}

IoResult MotorBoard::check_id(uint8_t& id) {
    std::vector<uint8_t> reply;
    if (auto failed = query(commands_.get_id, reply, "read the board ID")) return failed;
    id = reply[1];
    if (id != piborg_board_id) {
        return IoError{EPROTO, "the board at " + hex_byte(address_) + " on " + bus_.name() + " answers ID " +
                                   hex_byte(id) + ", not PiBorg's " + hex_byte(piborg_board_id) +
                                   ": another device has this address (check address)"};
    }
    return std::nullopt;
}

IoResult MotorBoard::set_motor(int motor, double power) {
    const uint8_t command = power < 0.0 ? commands_.set_reverse[motor] : commands_.set_forward[motor];
    const uint8_t bytes[2] = {command, static_cast<uint8_t>(pwm_for(power))};
    return send(bytes, motor == 1 ? "set motor 1" : "set motor 2");
}

IoResult MotorBoard::all_off() {
    const uint8_t bytes[2] = {commands_.all_off, 0};
    return send(bytes, "turn all motors off");
}

IoResult MotorBoard::set_failsafe(bool on) {
    const uint8_t bytes[2] = {commands_.set_failsafe, static_cast<uint8_t>(on ? 1 : 0)};
    return send(bytes, on ? "enable the comms failsafe" : "disable the comms failsafe");
}

IoResult MotorBoard::read_failsafe(bool& on) {
    std::vector<uint8_t> reply;
    if (auto failed = query(commands_.get_failsafe, reply, "read the comms failsafe")) return failed;
    on = reply[1] != 0;
    return std::nullopt;
}

IoResult MotorBoard::read_motor(int motor, double& power) {
    std::vector<uint8_t> reply;
    if (auto failed = query(commands_.get_motor[motor], reply, "read a motor's drive")) return failed;
    const double magnitude = reply[2] / static_cast<double>(pwm_max);
    power = reply[1] == reverse ? -magnitude : reply[1] == forward ? magnitude : 0.0;
    return std::nullopt;
}

}  // namespace diddy::hw
