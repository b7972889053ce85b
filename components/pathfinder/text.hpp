#pragma once
// Numbers in messages: short, and honest about NaN and infinity ("nan", "inf").

#include <string>

namespace diddy::pathfinder {

std::string number_text(double value);

}  // namespace diddy::pathfinder
