#include "mode_plan.hpp"

#include <diddy/component_status_t.hpp>

#include <algorithm>

namespace diddy::adaptation {
namespace {

InstanceRef resolved(const InstanceRef& ref, const World& world) { return {ref.instance, world.host_of(ref)}; }

bool runs(const World& world, const InstanceRef& ref) {
    const auto state = world.state_of(ref);
    return state && (state->state == component_status_t::ACTIVE || state->state == component_status_t::STARTING);
}

}  // namespace

std::vector<InstanceRef> managed_instances(const AdaptationSettings& settings) {
    std::vector<InstanceRef> managed;
    for (const auto& mode : settings.modes) {
        for (const auto& ref : mode.instances) {
            if (std::find(managed.begin(), managed.end(), ref) == managed.end()) managed.push_back(ref);
        }
    }
    return managed;
}

std::vector<Step> plan_switch(const AdaptationSettings& settings, const Mode& to, const World& world) {
    std::vector<Step> steps;
    const auto managed = managed_instances(settings);
    for (auto ref = managed.rbegin(); ref != managed.rend(); ++ref) {
        const bool wanted = std::find(to.instances.begin(), to.instances.end(), *ref) != to.instances.end();
        if (!wanted && runs(world, *ref)) steps.push_back({"stop", resolved(*ref, world)});
    }
    for (const auto& ref : to.instances) {
        if (!runs(world, ref)) steps.push_back({"start", resolved(ref, world)});
    }
    return steps;
}

std::vector<Step> undo(const std::vector<Step>& done) {
    std::vector<Step> steps;
    for (auto step = done.rbegin(); step != done.rend(); ++step) {
        steps.push_back({step->verb == "start" ? "stop" : "start", step->target});
    }
    return steps;
}

}  // namespace diddy::adaptation
