#include "motor_control/wiring.hpp"

namespace diddy::hw {

std::optional<MotorWiring> parse_wiring(const std::string& text) {
    if (text == "left") return MotorWiring{Side::left, false};
    if (text == "right") return MotorWiring{Side::right, false};
    if (text == "-left") return MotorWiring{Side::left, true};
    if (text == "-right") return MotorWiring{Side::right, true};
    return std::nullopt;
}

std::string to_string(MotorWiring wiring) {
    return std::string(wiring.inverted ? "-" : "") + (wiring.side == Side::left ? "left" : "right");
}

double output_for(MotorWiring wiring, double left, double right) {
    const double side = wiring.side == Side::left ? left : right;
    return wiring.inverted ? -side : side;
}

}  // namespace diddy::hw
