#include "boards/xloborg.hpp"

namespace diddy::hw {

std::optional<AxisMap> parse_axis_map(const std::array<std::string, 3>& text, std::string& why) {
    AxisMap map;
    std::array<bool, 3> used{};
    for (int body = 0; body < 3; ++body) {
        const std::string& axis = text[body];
        if (axis.size() != 2 || (axis[0] != '+' && axis[0] != '-') || axis[1] < 'x' || axis[1] > 'z') {
            why = "\"" + axis + "\": expected \"+x\", \"-x\", \"+y\", \"-y\", \"+z\" or \"-z\"";
            return std::nullopt;
        }
        const int chip = axis[1] - 'x';
        if (used[chip]) {
            why = std::string("chip axis ") + axis[1] + " is named twice: name each of x, y and z once";
            return std::nullopt;
        }
        used[chip] = true;
        map.from[body] = chip;
        map.sign[body] = axis[0] == '-' ? -1 : 1;
    }
    return map;
}

Xloborg::Xloborg(I2cBus& bus, XloborgSettings settings)
    : settings_(std::move(settings)),
      accel_(bus, settings_.accel_address, settings_.accel),
      mag_(bus, settings_.mag_address, settings_.mag) {}

IoResult Xloborg::setup() {
    if (auto failed = accel_.setup()) return failed;
    if (auto failed = mag_.setup()) return failed;
    samples_until_temperature_ = 0;
    return std::nullopt;
}

IoResult Xloborg::read(XloborgSample& sample) {
    std::optional<AccelerationSample> acceleration;
    if (auto failed = accel_.read(acceleration)) return failed;
    std::optional<FieldSample> field;
    if (auto failed = mag_.read(field)) return failed;
    if (samples_until_temperature_-- <= 0) {
        int8_t celsius = 0;
        if (auto failed = mag_.read_die_temperature(celsius)) return failed;
        temperature_c_ = celsius + settings_.temperature_offset_c;
        samples_until_temperature_ = settings_.temperature_every - 1;
    }
    sample.accel_mps2.reset();
    sample.field_ut.reset();
    if (acceleration) sample.accel_mps2 = settings_.accel_axes.apply(acceleration->mps2);
    if (field) sample.field_ut = settings_.mag_axes.apply(field->ut);
    sample.temperature_c = temperature_c_;
    return std::nullopt;
}

IoResult Xloborg::standby() {
    IoResult accel = accel_.standby();
    IoResult mag = mag_.standby();
    return accel ? accel : mag;
}

}  // namespace diddy::hw
