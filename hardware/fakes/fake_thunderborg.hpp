#pragma once
// PiBorg's ThunderBorg motor board (default address 0x15), at command level as PiBorg's
// ThunderBorg.py talks to it: a write is one transaction [command, value...]; a read is a
// write of the command byte alone, then a separate read of 6 bytes whose byte 0 echoes the
// command (fake_motor_board.hpp). Motor 1 is the A commands (8, 9, 10), motor 2 the B commands (11, 12, 13); ALL_OFF
// 14; drive faults 15, 16; SET_ALL_FWD/REV 17, 18; SET_FAILSAFE 19, GET_FAILSAFE 20;
// GET_BATT_VOLT 21 (10 bits, 36.3 V full scale); battery limits 22, 23 (kept through a
// brownout, as the board keeps them in EEPROM); LEDs 1-7; GET_ID 0x99 answers 0x15. A read
// with no command written before it answers zeros, and so does the read of a combined
// write-read (repeated start), as the boards did for PiBorg's old smbus reads on kernels
// after 4.4. Unknown commands are acknowledged and ignored.

#include "fakes/fake_motor_board.hpp"

#include <array>
#include <cstdint>

namespace diddy::hw::fakes {

class FakeThunderBorg final : public FakeMotorBoard {
public:
    static constexpr uint8_t default_address = 0x15;
    static constexpr int reply_length = 6;

    FakeThunderBorg() : FakeMotorBoard("ThunderBorg", reply_length) {}

    // What the board's battery monitor measures (GET_BATT_VOLT), volts.
    void set_battery_volts(double volts) { battery_volts_ = volts; }
    // The drive chip's fault flag of motor 1 or 2 (GET_DRIVE_A_FAULT, GET_DRIVE_B_FAULT).
    void set_drive_fault(int motor_number, bool fault);

private:
    void execute(uint8_t command, std::span<const uint8_t> values, int64_t now_us) override;
    void reply_to(uint8_t command, std::span<uint8_t> reply) const override;
    void reset_settings() override;

    double battery_volts_ = 12.0;
    std::array<bool, 3> drive_fault_{};
    // PiBorg's defaults, 7.0 V and 35.0 V, each as int(V / 36.3 * 255).
    std::array<uint8_t, 2> battery_limits_{49, 245};
    std::array<std::array<uint8_t, 3>, 2> led_colours_{};  // LED1, LED2: red, green, blue
    bool leds_show_battery_ = true;
};

}  // namespace diddy::hw::fakes
