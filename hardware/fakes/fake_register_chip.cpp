#include "fakes/fake_register_chip.hpp"

namespace diddy::hw::fakes {
namespace {

constexpr uint8_t status_register = 0x00;
constexpr uint8_t out_x_msb = 0x01;
constexpr uint8_t out_z_msb = 0x05;
constexpr uint8_t axis_ready(int axis) { return uint8_t(0x01 << axis); }
constexpr uint8_t axis_overwritten(int axis) { return uint8_t(0x10 << axis); }
constexpr uint8_t any_ready = 0x08;
constexpr uint8_t any_overwritten = 0x80;
constexpr uint8_t every_axis_ready = 0x07;

}  // namespace

void FakeRegisterChip::store_sample(std::span<uint8_t> registers, const std::array<uint16_t, 3>& outputs,
                                    bool samples_lost) {
    uint8_t& status = registers[status_register];
    for (int axis = 0; axis < 3; ++axis) {
        if (samples_lost || (status & axis_ready(axis)) != 0) status |= axis_overwritten(axis) | any_overwritten;
        registers[out_x_msb + 2 * axis] = uint8_t(outputs[axis] >> 8);
        registers[out_x_msb + 2 * axis + 1] = uint8_t(outputs[axis] & 0xFF);
        status |= axis_ready(axis);
    }
    status |= any_ready;
}

void FakeRegisterChip::note_read(std::span<uint8_t> registers, uint8_t reg) {
    const bool an_msb = reg >= out_x_msb && reg <= out_z_msb && (reg - out_x_msb) % 2 == 0;
    if (!an_msb) return;
    uint8_t& status = registers[status_register];
    const int axis = (reg - out_x_msb) / 2;
    status &= uint8_t(~(axis_ready(axis) | axis_overwritten(axis)));
    if ((status & every_axis_ready) == 0) status &= uint8_t(~(any_ready | any_overwritten));
}

int FakeRegisterChip::on_write(std::span<const uint8_t> bytes, int64_t now_us) {
    advance(now_us);
    if (bytes.empty()) return 0;  // the address alone: a probe, acknowledged
    pointer_ = bytes[0];
    for (const uint8_t value : bytes.subspan(1)) {
        write_register(pointer_, value, now_us);
        pointer_ = pointer_ >= last_register_ ? 0 : pointer_ + 1;
    }
    return 0;
}

int FakeRegisterChip::on_read(std::span<uint8_t> into, int64_t now_us) {
    advance(now_us);
    for (uint8_t& byte : into) {
        byte = read_register(pointer_);
        pointer_ = next_read_address(pointer_);
    }
    return 0;
}

void FakeRegisterChip::advance(int64_t now_us) {
    if (!active() || now_us < next_update_us_) return;
    const int64_t period = sample_period_us();
    const int64_t samples_due = (now_us - next_update_us_) / period + 1;
    update_outputs(samples_due > 1);
    next_update_us_ += samples_due * period;
}

}  // namespace diddy::hw::fakes
