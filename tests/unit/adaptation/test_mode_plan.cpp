// A mode switch does only the difference, stops before it starts, and is undone in reverse.

#include "mode_plan.hpp"

#include "config_text.hpp"

#include <diddy/component_status_t.hpp>

#include "states.hpp"

#include <catch2/catch.hpp>

using namespace diddy::adaptation;
using diddy::component_status_t;

namespace {

std::vector<std::string> texts(const std::vector<Step>& steps) {
    std::vector<std::string> result;
    for (const auto& step : steps) result.push_back(step.text());
    return result;
}

}  // namespace

TEST_CASE("mode plan: only the difference, stops first, then starts in the mode's order", "[mode_plan]") {
    const AdaptationSettings settings = test::settings_from(R"(
initial_mode = "normal"
[modes]
normal = ["magnetometer", "pathfinder", "robot"]
degraded = ["mag_b", "pathfinder", "robot", "logger@other"]
)");
    World world(0);
    world.set_own_host("sim");
    world.host_status("sim",
                      {{"magnetometer", {state::active, 0, ""}},
                       {"mag_b", {state::resolved, 0, ""}},
                       {"pathfinder", {state::active, 0, ""}},
                       {"robot", {state::active, 0, ""}},
                       {"simulator", {state::active, 0, ""}}},
                      0);
    world.host_status("other", {{"logger", {state::resolved, 0, ""}}}, 0);
    const auto to_degraded = plan_switch(settings, *settings.mode("degraded"), world);
    CHECK(texts(to_degraded) ==
          std::vector<std::string>{"stop magnetometer@sim", "start mag_b@sim", "start logger@other"});
    // Already in normal: nothing to do; the simulator, in no mode, is never touched.
    CHECK(plan_switch(settings, *settings.mode("normal"), world).empty());
    CHECK(texts(undo(to_degraded)) ==
          std::vector<std::string>{"stop logger@other", "stop mag_b@sim", "start magnetometer@sim"});
}
