#include "component_actions.hpp"

#include "lifecycle.hpp"  // core/host: the one table of which request is legal in which state

namespace diddy::panel {

std::vector<std::string> component_actions(int8_t state, bool isolated, bool panel_itself) {
    const bool known = state >= static_cast<int8_t>(host::State::Installed) &&
                       state <= static_cast<int8_t>(host::State::Failed);
    if (panel_itself || !known) return {};
    using host::Verb;
    const auto the_state = static_cast<host::State>(state);
    const auto allowed = [&](Verb verb) { return !host::refusal(the_state, verb, "it").has_value(); };
    std::vector<std::string> actions;
    if (allowed(Verb::Start)) actions.emplace_back("start");
    if (allowed(Verb::Stop)) actions.emplace_back("stop");
    if (allowed(Verb::Reload)) actions.emplace_back("reload");
    if (allowed(Verb::Reload) && !isolated) actions.emplace_back("isolate");  // as ComponentHost::isolate
    if (allowed(Verb::Uninstall)) actions.emplace_back("uninstall");
    return actions;
}

}  // namespace diddy::panel
