#pragma once
// Which side of the robot a board's motor output drives, and whether it is inverted. The
// DiddyBorg's two sides are mounted facing opposite ways, so PiBorg's scripts drive motor 1
// with the right side's power and motor 2 with minus the left's: "right" and "-left".

#include <optional>
#include <string>

namespace diddy::hw {

enum class Side { left, right };

struct MotorWiring {
    Side side;
    bool inverted;
};

inline constexpr MotorWiring diddyborg_motor1{Side::right, false};
inline constexpr MotorWiring diddyborg_motor2{Side::left, true};

// "left", "right", "-left", "-right"; nullopt for anything else.
std::optional<MotorWiring> parse_wiring(const std::string& text);
std::string to_string(MotorWiring wiring);

// The output for a motor wired so, from the sides' powers (each -1..1).
double output_for(MotorWiring wiring, double left, double right);

}  // namespace diddy::hw
