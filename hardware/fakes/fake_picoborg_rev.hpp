#pragma once
// PiBorg's PicoBorg Reverse motor board (default address 0x44), at command level as PiBorg's
// PicoBorgRev.py talks to it: writes [command, value...]; reads are a write of the command
// byte, then a separate read of 4 bytes echoing it (fake_motor_board.hpp). Motor 1 is the B commands (6, 7, 8) and
// motor 2 the A commands (3, 4, 5), swapped against the ThunderBorg; ALL_OFF 9; RESET_EPO 10,
// GET_EPO 11, SET_EPO_IGNORE 12, GET_EPO_IGNORE 13; GET_DRIVE_FAULT 14; SET_ALL_FWD/REV 15,
// 16; SET_FAILSAFE 17, GET_FAILSAFE 18; LED 1, 2; GET_ID 0x99 answers 0x15. The encoder
// commands (19-29) and unknown ones are acknowledged and ignored; a read of a combined
// write-read (repeated start) answers zeros, as for the ThunderBorg.
//
// The EPO (emergency power off): while its loop is open (no jumper or switch fitted, or the
// switch pressed) and EPO ignore is off, the EPO latches and forces the motors off; motor
// commands are then acknowledged and do nothing until RESET_EPO with the loop closed again
// (or EPO ignore on). GET_EPO reports the latch.

#include "fakes/fake_motor_board.hpp"

#include <array>
#include <cstdint>

namespace diddy::hw::fakes {

class FakePicoBorgRev final : public FakeMotorBoard {
public:
    static constexpr uint8_t default_address = 0x44;
    static constexpr int reply_length = 4;

    FakePicoBorgRev() : FakeMotorBoard("PicoBorg Reverse", reply_length) {}

    void advance(int64_t now_us) override;

    // The EPO loop: open trips the EPO (it stays tripped after closing, until RESET_EPO).
    void set_epo_loop_closed(bool closed);
    bool epo_tripped() const { return epo_tripped_; }
    void set_drive_fault(bool fault) { drive_fault_ = fault; }

private:
    void execute(uint8_t command, std::span<const uint8_t> values, int64_t now_us) override;
    void reply_to(uint8_t command, std::span<uint8_t> reply) const override;
    void reset_settings() override;
    bool motors_held_off() const override { return epo_tripped_ && !epo_ignore_; }
    // Latches the EPO when its loop is open, and holds the motors off while it stops them.
    void check_epo();

    bool epo_loop_closed_ = true;
    bool epo_tripped_ = false;
    bool epo_ignore_ = false;
    bool drive_fault_ = false;
    bool led_ = false;
};

}  // namespace diddy::hw::fakes
