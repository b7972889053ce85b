#pragma once
// diddy-ctl adaptation: what every adaptation component on the bus says of itself on
// DIDDY_ADAPTATION_STATUS: its mode, each rule's state (armed, holding since, fired N times,
// cooling down, limited) and its last decisions.

#include "bus.hpp"

#include <chrono>

namespace diddy::ctl {

// Exit codes as in main.cpp: 0 shown, 3 no adaptation component reported within `timeout`.
// robot: only the adaptation of this robot; "" for every robot's.
int show_adaptation(runtime::Bus& bus, const std::string& robot, std::chrono::milliseconds timeout, bool json);

}  // namespace diddy::ctl
