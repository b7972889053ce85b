#include "lifecycle.hpp"

#include <diddy/component_states.hpp>

namespace diddy::host {

static_assert(static_cast<int8_t>(State::Installed) == component_status_t::INSTALLED);
static_assert(static_cast<int8_t>(State::Resolved) == component_status_t::RESOLVED);
static_assert(static_cast<int8_t>(State::Starting) == component_status_t::STARTING);
static_assert(static_cast<int8_t>(State::Active) == component_status_t::ACTIVE);
static_assert(static_cast<int8_t>(State::Stopping) == component_status_t::STOPPING);
static_assert(static_cast<int8_t>(State::Uninstalled) == component_status_t::UNINSTALLED);
static_assert(static_cast<int8_t>(State::Failed) == component_status_t::FAILED);

const char* to_string(State state) { return diddy::component_state_name(static_cast<int8_t>(state)); }

const char* to_string(Verb verb) {
    switch (verb) {
        case Verb::Start: return "start";
        case Verb::Stop: return "stop";
        case Verb::Reload: return "reload";
        case Verb::Uninstall: return "uninstall";
    }
    return "unknown";
}

std::optional<std::string> refusal(State state, Verb verb, const std::string& name) {
    const std::string is = name + " is " + to_string(state);
    if (state == State::Starting || state == State::Stopping) {
        return "cannot " + std::string(to_string(verb)) + " " + name + " while it is " + to_string(state) +
               "; try again when it has settled";
    }
    if (state == State::Uninstalled) {
        return is + "; install it again first";
    }
    switch (verb) {
        case Verb::Start:
            if (state == State::Active) return is + " already; nothing to start";
            return std::nullopt;  // Installed, Resolved and Failed can all be (re)started
        case Verb::Stop:
            if (state == State::Active) return std::nullopt;
            if (state == State::Failed) return is + " and not running; nothing to stop (reload or uninstall it)";
            return is + " and not running; nothing to stop";
        case Verb::Reload:
        case Verb::Uninstall:
            return std::nullopt;
    }
    return "unknown request";
}

}  // namespace diddy::host
