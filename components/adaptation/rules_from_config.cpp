#include "rules_from_config.hpp"

#include "channel_catalog.hpp"
#include "rule_text.hpp"

#include <algorithm>
#include <cmath>
#include <set>

namespace diddy::adaptation {
namespace {

const KnownKeys kRuleKeys{"name",        "when",      "for_ms", "clear_when", "clear_for_ms",
                          "cooldown_ms", "max_fires", "per_s",  "do",         "on_clear"};

class RuleReader {
public:
    RuleReader(const Config& config, const std::string& self) : config_(config), self_(self) {}

    std::string where(const std::string& rule) const {
        return "config [" + config_.section() + "] rule '" + rule + "'";
    }
    static std::string fix() { return "; fix the rule in the host's config file"; }

    std::vector<std::string> strings(const toml::node* node, const std::string& rule, const std::string& key) const {
        std::vector<std::string> values;
        if (node == nullptr) return values;
        if (const auto single = node->value<std::string>()) return {*single};
        const toml::array* list = node->as_array();
        bool fits = list != nullptr;
        for (std::size_t i = 0; fits && i < list->size(); ++i) {
            const auto value = list->get(i)->value<std::string>();
            fits = value.has_value();
            if (fits) values.push_back(*value);
        }
        if (!fits) throw ConfigError(where(rule) + " " + key + ": expected a string or a list of strings" + fix());
        return values;
    }

    int64_t milliseconds(const toml::table& entry, const std::string& rule, const std::string& key) const {
        const toml::node* node = entry.get(key);
        if (node == nullptr) return 0;
        const auto value = node->value<double>();
        if (!value || !std::isfinite(*value) || *value < 0 || *value > 86'400'000) {
            throw ConfigError(where(rule) + " " + key + ": expected a number of milliseconds from 0 to a day" + fix());
        }
        return static_cast<int64_t>(std::llround(*value));
    }

    Condition condition(const toml::node& node, const std::string& rule, const std::string& key) const {
        if (const auto text = node.value<std::string>()) return checked(*text, rule, key);
        const toml::table* table = node.as_table();
        if (table == nullptr || table->size() != 1 || !(table->contains("all") || table->contains("any"))) {
            throw ConfigError(where(rule) + " " + key +
                              ": expected a condition string, or { all = [...] } or { any = [...] } of them" + fix());
        }
        Condition combined;
        const bool all = table->contains("all");
        combined.kind = all ? Condition::Kind::all : Condition::Kind::any;
        const toml::array* list = table->get(all ? "all" : "any")->as_array();
        if (list == nullptr || list->empty()) {
            throw ConfigError(where(rule) + " " + key + ": " + (all ? "all" : "any") + " needs a list of conditions" + fix());
        }
        for (const auto& child : *list) {
            combined.children.push_back(condition(child, rule, key));
            combined.text += (combined.text.empty() ? "" : (all ? " and " : " or ")) + combined.children.back().text;
        }
        combined.text = "(" + combined.text + ")";
        return combined;
    }

    Condition checked(const std::string& text, const std::string& rule, const std::string& key) const {
        Condition condition;
        try {
            condition = parse_condition(text);
        } catch (const ParseError& error) {
            throw ConfigError(where(rule) + " " + key + ": " + error.what() + fix());
        }
        const std::string* channel = condition.kind == Condition::Kind::field     ? &condition.field.channel
                                     : condition.kind == Condition::Kind::silence ? &condition.silence.channel
                                                                                  : nullptr;
        if (channel == nullptr) return condition;
        const ChannelEntry* entry = find_channel(*channel);
        if (entry == nullptr) {
            throw ConfigError(where(rule) + " " + key + " '" + text + "': unknown channel " + *channel +
                              "; the channels a rule can watch: " + known_channels() + fix());
        }
        const std::string& sensor =
            condition.kind == Condition::Kind::field ? condition.field.sensor : condition.silence.sensor;
        if (!sensor.empty() && entry->sensor_field.empty()) {
            throw ConfigError(where(rule) + " " + key + " '" + text + "': " + entry->type +
                              " names no sender, so [" + sensor + "] cannot select one; remove it" + fix());
        }
        if (condition.kind == Condition::Kind::field &&
            std::find(entry->fields.begin(), entry->fields.end(), condition.field.field) == entry->fields.end()) {
            std::string fields;
            for (const auto& field : entry->fields) fields += (fields.empty() ? "" : ", ") + field;
            throw ConfigError(where(rule) + " " + key + " '" + text + "': " + entry->type + " has no numeric field '" +
                              condition.field.field + "'; its fields: " + fields + fix());
        }
        return condition;
    }

    std::vector<Action> actions(const toml::table& entry, const std::string& rule, const std::string& key,
                                const AdaptationSettings& settings, bool wildcard) const {
        std::vector<Action> actions;
        for (const auto& text : strings(entry.get(key), rule, key)) {
            Action action;
            try {
                action = parse_action(text);
            } catch (const ParseError& error) {
                throw ConfigError(where(rule) + " " + key + ": " + error.what() + fix());
            }
            if (action.kind == Action::Kind::mode && settings.mode(action.mode) == nullptr) {
                throw ConfigError(where(rule) + " " + key + " '" + text + "': no mode named '" + action.mode +
                                  "'; the modes: " + mode_names(settings) + fix());
            }
            const bool placeholder = action.target.text().find('{') != std::string::npos;
            if (placeholder && !wildcard) {
                throw ConfigError(where(rule) + " " + key + " '" + text +
                                  "': {instance} and {host} name what a \"*\" in the condition matched, and this "
                                  "rule's condition has no \"*\"" + fix());
            }
            const bool stops = action.kind == Action::Kind::stop || action.kind == Action::Kind::uninstall ||
                               action.kind == Action::Kind::reload;
            if (stops && action.target.instance == self_ && action.target.host.empty()) {
                throw ConfigError(where(rule) + " " + key + " '" + text + "': would stop the adaptation component " +
                                  self_ + " itself, which then could not finish it; leave it out" + fix());
            }
            actions.push_back(action);
        }
        return actions;
    }

    static std::string mode_names(const AdaptationSettings& settings) {
        std::string names;
        for (const auto& mode : settings.modes) names += (names.empty() ? "" : ", ") + mode.name;
        return names.empty() ? "none (add [" "adaptation.modes])" : names;
    }

    Rule rule(const toml::table& entry, std::size_t index, const AdaptationSettings& settings) const {
        Rule rule;
        const std::string numbered = "#" + std::to_string(index + 1);
        const auto name = entry.get("name") ? entry.get("name")->value<std::string>() : std::nullopt;
        if (!name || name->empty()) {
            throw ConfigError(where(numbered) + ": every rule needs a name, e.g. name = \"compass-fallback\"" + fix());
        }
        rule.name = *name;
        const auto places = config_.places_under("rule[" + std::to_string(index + 1) + "]");
        if (const auto unknown = kRuleKeys.unknown_in(entry, places); !unknown.empty()) {
            throw ConfigError(where(rule.name) + ": " + KnownKeys::describe(unknown) + "; a rule's keys: " +
                              kRuleKeys.listed() + fix());
        }
        if (!entry.contains("when")) throw ConfigError(where(rule.name) + ": no `when`: a rule needs a condition" + fix());
        rule.when = condition(*entry.get("when"), rule.name, "when");
        if (entry.contains("clear_when")) rule.clear_when = condition(*entry.get("clear_when"), rule.name, "clear_when");
        rule.hold_us = milliseconds(entry, rule.name, "for_ms") * 1000;
        rule.clear_hold_us = milliseconds(entry, rule.name, "clear_for_ms") * 1000;
        rule.cooldown_us = milliseconds(entry, rule.name, "cooldown_ms") * 1000;
        if (const toml::node* fires = entry.get("max_fires")) {
            const auto value = fires->value_exact<int64_t>();
            if (!value || *value < 1 || *value > 1'000'000) {
                throw ConfigError(where(rule.name) + " max_fires: expected an integer from 1 to 1000000" + fix());
            }
            rule.max_fires = static_cast<int>(*value);
            const auto window = entry.get("per_s") ? entry.get("per_s")->value<double>() : std::nullopt;
            if (!window || !std::isfinite(*window) || *window <= 0 || *window > 86'400) {
                throw ConfigError(where(rule.name) +
                                  " max_fires: needs per_s, the window in seconds (above 0, at most a day), e.g. "
                                  "max_fires = 3 with per_s = 60" + fix());
            }
            rule.window_us = std::llround(*window * 1e6);
        } else if (entry.contains("per_s")) {
            throw ConfigError(where(rule.name) + " per_s: is the window of max_fires; set max_fires too" + fix());
        }
        const bool wildcard = rule.when.has_wildcard();
        rule.actions = actions(entry, rule.name, "do", settings, wildcard);
        rule.clear_actions = actions(entry, rule.name, "on_clear", settings, wildcard);
        if (rule.actions.empty()) {
            throw ConfigError(where(rule.name) + ": no `do`: a rule needs an action, e.g. do = [\"log it happened\"]" + fix());
        }
        return rule;
    }

private:
    const Config& config_;
    const std::string& self_;
};

std::vector<Mode> modes_from(const Config& config, const std::string& self) {
    std::vector<Mode> modes;
    if (!config.contains("modes")) return modes;
    const toml::table* table = config.table().get("modes")->as_table();
    const std::string where = "config [" + config.section() + "] modes";
    if (table == nullptr) {
        throw ConfigError(where + ": expected a table of mode = [instances], e.g. [" + config.section() +
                          ".modes] normal = [\"magnetometer\"]; fix it in the host's config file");
    }
    for (const auto& [name, value] : *table) {
        Mode mode{std::string(name.str()), {}};
        const toml::array* list = value.as_array();
        if (list == nullptr) {
            throw ConfigError(where + "." + mode.name + ": expected a list of instance names; fix it in the host's config file");
        }
        for (const auto& item : *list) {
            const auto text = item.value<std::string>();
            InstanceRef ref;
            try {
                if (!text) throw ParseError("expected a string");
                ref = parse_instance(*text);
            } catch (const ParseError& error) {
                throw ConfigError(where + "." + mode.name + ": " + error.what() + "; fix it in the host's config file");
            }
            if (ref.instance == "*" || ref.host == "*" || ref.text().find('{') != std::string::npos) {
                throw ConfigError(where + "." + mode.name + ": '" + *text + "': a mode names instances one by one; fix it in the host's config file");
            }
            if (ref.instance == self && ref.host.empty()) {
                throw ConfigError(where + "." + mode.name + ": '" + *text + "' is the adaptation component itself: a "
                                  "switch to a mode without it would stop it; leave it out of every mode");
            }
            mode.instances.push_back(ref);
        }
        modes.push_back(mode);
    }
    return modes;
}

}  // namespace

std::string idle_notice(const AdaptationSettings& settings, const std::string& section) {
    if (!settings.rules.empty() || !settings.initial_mode.empty()) return "";
    return "no rules configured: idle, it watches nothing and changes nothing; to adapt, add [[" + section +
           ".rule]] tables (and [" + section + ".modes]) to the host's config (docs/adaptation.md)";
}

AdaptationSettings settings_from_config(const Config& config, const std::string& self) {
    AdaptationSettings settings;
    settings.dry_run = config.get<bool>("dry_run", false);
    settings.check_period_us = config.get<int64_t>("check_period_ms", 10, diddy::duration_ms()) * 1000;
    settings.request_timeout_ms = config.get<int64_t>("request_timeout_ms", 2000, diddy::duration_ms());
    settings.host_wait_ms = config.get<int64_t>("host_wait_ms", 5000, diddy::duration_ms());
    settings.modes = modes_from(config, self);
    settings.initial_mode = config.get<std::string>("initial_mode", "");
    if (!settings.initial_mode.empty() && settings.mode(settings.initial_mode) == nullptr) {
        throw ConfigError("config [" + config.section() + "] initial_mode = \"" + settings.initial_mode +
                          "\": no such mode; the modes: " + RuleReader::mode_names(settings) +
                          "; fix it in the host's config file");
    }
    if (config.contains("rule")) {
        const toml::array* rules = config.table().get("rule")->as_array();
        if (rules == nullptr || !rules->is_array_of_tables()) {
            throw ConfigError("config [" + config.section() + "] rule: expected [[" + config.section() +
                              ".rule]] tables; fix it in the host's config file");
        }
        RuleReader reader(config, self);
        std::set<std::string> names;
        for (std::size_t i = 0; i < rules->size(); ++i) {
            Rule rule = reader.rule(*rules->get(i)->as_table(), i, settings);
            if (!names.insert(rule.name).second) {
                throw ConfigError(reader.where(rule.name) + ": two rules have this name; rename one" + RuleReader::fix());
            }
            settings.rules.push_back(std::move(rule));
        }
    }
    return settings;  // no rules and no initial_mode: an idle adaptation (idle_notice), not a mistake
}

}  // namespace diddy::adaptation
