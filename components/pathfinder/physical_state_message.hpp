#pragma once
// What the pathfinder publishes on DIDDY_PHYSICAL_STATE: a physical state as physical_state_t,
// with the pathfinder's estimator and its late-sample counts. The component and the benchmark's
// in-process loop (bench/limit) build the message here.

#include "pathfinder.hpp"

#include <diddy/physical_state_t.hpp>

namespace diddy::pathfinder {

diddy::physical_state_t physical_state_message(const PhysicalState& state, const Pathfinder& pathfinder);

}  // namespace diddy::pathfinder
