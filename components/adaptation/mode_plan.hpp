#pragma once
// What a mode switch does: only the difference. The managed instances are those any mode
// names; a switch to mode M stops the managed ones that run and are not in M (in the reverse
// of the order the modes list them, so what depends on a sensor stops before it) and then
// starts those of M that do not run (in M's order). If a step fails, the steps done are undone
// in reverse: what was started is stopped, what was stopped is started again.

#include "rules.hpp"
#include "world.hpp"

#include <string>
#include <vector>

namespace diddy::adaptation {

struct Step {
    std::string verb;     // "start", "stop"
    InstanceRef target;   // with its host resolved
    std::string text() const { return verb + " " + target.text(); }
};

std::vector<Step> plan_switch(const AdaptationSettings& settings, const Mode& to, const World& world);
std::vector<Step> undo(const std::vector<Step>& done);

// The instances named by any mode, once each, in the order first named.
std::vector<InstanceRef> managed_instances(const AdaptationSettings& settings);

}  // namespace diddy::adaptation
