#include "rules.hpp"

#include <algorithm>

namespace diddy::adaptation {

std::string InstanceRef::text() const { return host.empty() ? instance : instance + "@" + host; }

const char* comparison_text(Comparison comparison) {
    switch (comparison) {
        case Comparison::less: return "<";
        case Comparison::less_equal: return "<=";
        case Comparison::greater: return ">";
        case Comparison::greater_equal: return ">=";
        case Comparison::equal: return "==";
        case Comparison::not_equal: return "!=";
    }
    return "?";
}

bool compare(double value, Comparison comparison, double threshold) {
    switch (comparison) {
        case Comparison::less: return value < threshold;
        case Comparison::less_equal: return value <= threshold;
        case Comparison::greater: return value > threshold;
        case Comparison::greater_equal: return value >= threshold;
        case Comparison::equal: return value == threshold;
        case Comparison::not_equal: return value != threshold;
    }
    return false;
}

bool Condition::has_wildcard() const {
    if (kind == Kind::state) return state.target.instance == "*" || state.target.host == "*";
    return std::any_of(children.begin(), children.end(), [](const Condition& child) { return child.has_wildcard(); });
}

bool Action::is_host_request() const {
    return kind == Kind::start || kind == Kind::stop || kind == Kind::reload || kind == Kind::install ||
           kind == Kind::uninstall;
}

const char* verb(Action::Kind kind) {
    switch (kind) {
        case Action::Kind::start: return "start";
        case Action::Kind::stop: return "stop";
        case Action::Kind::reload: return "reload";
        case Action::Kind::install: return "install";
        case Action::Kind::uninstall: return "uninstall";
        case Action::Kind::mode: return "mode";
        case Action::Kind::cancel_route: return "cancel_route";
        case Action::Kind::limit_power: return "limit_power";
        case Action::Kind::log: return "log";
    }
    return "?";
}

const Mode* AdaptationSettings::mode(const std::string& name) const {
    const auto found = std::find_if(modes.begin(), modes.end(), [&](const Mode& mode) { return mode.name == name; });
    return found == modes.end() ? nullptr : &*found;
}

}  // namespace diddy::adaptation
