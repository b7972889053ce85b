#include "rule_text.hpp"

#include <diddy/component_states.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <regex>
#include <utility>

namespace diddy::adaptation {
namespace {

std::string trimmed(const std::string& text) {
    const auto first = text.find_first_not_of(" \t");
    if (first == std::string::npos) return "";
    const auto last = text.find_last_not_of(" \t");
    return text.substr(first, last - first + 1);
}

double number(const std::string& text, const std::string& whole) {
    try {
        std::size_t used = 0;
        const double value = std::stod(text, &used);
        if (used == text.size() && std::isfinite(value)) return value;
    } catch (const std::exception&) {
    }
    throw ParseError("'" + whole + "': '" + text + "' is not a finite number");
}

std::optional<Comparison> comparison_from(const std::string& text) {
    static const std::array<std::pair<const char*, Comparison>, 6> names{{{"<", Comparison::less},
                                                                         {"<=", Comparison::less_equal},
                                                                         {">", Comparison::greater},
                                                                         {">=", Comparison::greater_equal},
                                                                         {"==", Comparison::equal},
                                                                         {"!=", Comparison::not_equal}}};
    for (const auto& [name, comparison] : names) {
        if (text == name) return comparison;
    }
    return std::nullopt;
}

const std::string kChannel = R"(([A-Za-z_][A-Za-z0-9_]*)(?:\[([^\]]*)\])?)";
const std::string kExamples =
    "expected e.g. 'DIDDY_BATTERY.volts < 10.8', 'DIDDY_RAW_MAG[sim_mag] silent 300 ms' or "
    "'magnetometer@sim is FAILED'";

}  // namespace

InstanceRef parse_instance(const std::string& text) {
    const std::string whole = trimmed(text);
    const auto at = whole.rfind('@');
    InstanceRef ref{whole, ""};
    if (at != std::string::npos) ref = {whole.substr(0, at), whole.substr(at + 1)};
    if (ref.instance.empty() || (at != std::string::npos && ref.host.empty()) ||
        whole.find_first_of(" \t") != std::string::npos) {
        throw ParseError("'" + text + "': expected an instance name, or NAME@HOST");
    }
    return ref;
}

Condition parse_condition(const std::string& raw) {
    const std::string text = trimmed(raw);
    std::smatch match;
    Condition condition;
    condition.text = text;
    static const std::regex field(kChannel + R"(\.([A-Za-z_][A-Za-z0-9_]*)\s*(<=|>=|==|!=|<|>)\s*(\S+))");
    static const std::regex silence(kChannel + R"(\s+silent\s+(\S+?)\s*(ms|s))");
    static const std::regex state(R"((\S+)\s+is\s+(not\s+)?([A-Za-z]+))");
    if (std::regex_match(text, match, field)) {
        condition.kind = Condition::Kind::field;
        condition.field = {match[1], match[2], match[3], *comparison_from(match[4]), number(match[5], text)};
        return condition;
    }
    if (std::regex_match(text, match, silence)) {
        const double amount = number(match[3], text);
        const double us = amount * (match[4] == "ms" ? 1e3 : 1e6);
        if (us < 1e3 || us > 86'400e6) {
            throw ParseError("'" + text + "': a silence lasts from 1 ms to a day");
        }
        condition.kind = Condition::Kind::silence;
        condition.silence = {match[1], match[2], static_cast<int64_t>(std::llround(us))};
        return condition;
    }
    if (std::regex_match(text, match, state)) {
        const auto wanted = component_state_from_name(match[3]);
        if (!wanted) {
            throw ParseError("'" + text + "': '" + match[3].str() +
                             "' is no state; the states: INSTALLED, RESOLVED, STARTING, ACTIVE, STOPPING, "
                             "UNINSTALLED, FAILED");
        }
        condition.kind = Condition::Kind::state;
        condition.state = {parse_instance(match[1]), *wanted, match[2].matched};
        return condition;
    }
    throw ParseError("'" + text + "': " + kExamples);
}

Action parse_action(const std::string& raw) {
    const std::string text = trimmed(raw);
    Action action;
    action.text = text;
    const auto space = text.find_first_of(" \t");
    const std::string word = text.substr(0, space);
    const std::string rest = space == std::string::npos ? "" : trimmed(text.substr(space));
    static const std::array<std::pair<const char*, Action::Kind>, 5> requests{{{"start", Action::Kind::start},
                                                                              {"stop", Action::Kind::stop},
                                                                              {"reload", Action::Kind::reload},
                                                                              {"uninstall", Action::Kind::uninstall},
                                                                              {"install", Action::Kind::install}}};
    for (const auto& [name, kind] : requests) {
        if (word != name) continue;
        action.kind = kind;
        if (rest.empty()) throw ParseError("'" + text + "': " + word + " what? e.g. '" + word + " mag_b@sim'");
        if (kind != Action::Kind::install) {
            action.target = parse_instance(rest);
            return action;
        }
        // install [NAME=]PATH[@HOST], as diddy-host --load and diddy-ctl install take it
        std::string spec = rest;
        const auto at = spec.rfind('@');
        const bool names_host = at != std::string::npos && spec.find('/', at) == std::string::npos;
        if (names_host) {
            action.target.host = spec.substr(at + 1);
            spec = spec.substr(0, at);
        }
        const auto equals = spec.find('=');
        if (equals != std::string::npos) {
            action.target.instance = spec.substr(0, equals);
            spec = spec.substr(equals + 1);
        }
        action.path = spec;
        if (action.path.empty() || (names_host && action.target.host.empty())) {
            throw ParseError("'" + text + "': expected 'install [NAME=]PATH[@HOST]'");
        }
        return action;
    }
    if (word == "mode") {
        if (rest.empty() || rest.find_first_of(" \t") != std::string::npos) {
            throw ParseError("'" + text + "': expected 'mode NAME'");
        }
        action.kind = Action::Kind::mode;
        action.mode = rest;
        return action;
    }
    if (word == "cancel_route" && rest.empty()) {
        action.kind = Action::Kind::cancel_route;
        return action;
    }
    if (word == "limit_power") {
        action.kind = Action::Kind::limit_power;
        action.percent = number(rest, text);
        if (action.percent < 0.0 || action.percent > 100.0) {
            throw ParseError("'" + text + "': the power limit is a percentage from 0 to 100");
        }
        return action;
    }
    if (word == "log" && !rest.empty()) {
        action.kind = Action::Kind::log;
        return action;
    }
    throw ParseError("'" + text +
                     "': unknown action; the actions: mode NAME, start|stop|reload|uninstall NAME[@HOST], "
                     "install [NAME=]PATH[@HOST], cancel_route, limit_power PERCENT, log TEXT");
}

}  // namespace diddy::adaptation
