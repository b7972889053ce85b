#include "lifecycle.hpp"

namespace diddy::host {

const char* to_string(State state) {
    switch (state) {
        case State::Installed: return "INSTALLED";
        case State::Resolved: return "RESOLVED";
        case State::Starting: return "STARTING";
        case State::Active: return "ACTIVE";
        case State::Stopping: return "STOPPING";
        case State::Uninstalled: return "UNINSTALLED";
        case State::Failed: return "FAILED";
    }
    return "UNKNOWN";
}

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
