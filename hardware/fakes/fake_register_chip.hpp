#pragma once
// What both of the XLoBorg's fake chips share, as the chips do: a register pointer set by a
// write's first byte, writes going on to the next registers (wrapping after the last), reads
// going on by the chip's own auto-increment, and outputs that update at the data rate while the
// chip is active, in the bus's time (only the newest of several samples due is kept).

#include "fakes/fake_i2c_device.hpp"

#include <array>
#include <cstdint>
#include <span>

namespace diddy::hw::fakes {

class FakeRegisterChip : public FakeI2cDevice {
public:
    int on_write(std::span<const uint8_t> bytes, int64_t now_us) final;
    int on_read(std::span<uint8_t> into, int64_t now_us) final;
    void advance(int64_t now_us) final;

    virtual bool active() const = 0;
    // The time between two output updates at the configured data rate.
    virtual int64_t sample_period_us() const = 0;

protected:
    explicit FakeRegisterChip(uint8_t last_register) : last_register_(last_register) {}

    virtual void write_register(uint8_t reg, uint8_t value, int64_t now_us) = 0;
    virtual uint8_t read_register(uint8_t reg) = 0;  // with the side effects a read has on the chip
    virtual uint8_t next_read_address(uint8_t reg) const = 0;
    // New output values; `samples_lost` when more than one came due since the last.
    virtual void update_outputs(bool samples_lost) = 0;

    // Both chips keep a status register at 0x00 (XDR, YDR, ZDR in bits 0-2, ZYXDR bit 3; the
    // overwrite flags XOW.. in bits 4-6, ZYXOW bit 7) and the three big-endian outputs after it,
    // 0x01 .. 0x06.
    //
    // A new sample: the outputs, each axis ready, and overwritten when its last was not read
    // (or `samples_lost`: more than one came due).
    static void store_sample(std::span<uint8_t> registers, const std::array<uint16_t, 3>& outputs, bool samples_lost);
    // A read of `reg`: an output's MSB clears its axis's flags, and ZYXDR and ZYXOW clear once
    // every axis has been read.
    static void note_read(std::span<uint8_t> registers, uint8_t reg);

    // Activated at now_us: the first sample takes one period.
    void start_sampling(int64_t now_us) { next_update_us_ = now_us + sample_period_us(); }
    void stop_sampling() { next_update_us_ = 0; }

private:
    const uint8_t last_register_;
    uint8_t pointer_ = 0;
    int64_t next_update_us_ = 0;
};

}  // namespace diddy::hw::fakes
