#include "world.hpp"

#include <diddy/component_states.hpp>

#include <fmt/format.h>

#include <algorithm>

namespace diddy::adaptation {

void World::observe(const std::string& channel, const Observation& observation, int64_t utime) {
    heard_[{channel, ""}] = {utime, observation};
    if (!observation.sensor.empty()) heard_[{channel, observation.sensor}] = {utime, observation};
}

void World::host_status(const std::string& host, const std::map<std::string, InstanceState>& instances,
                        int64_t now_utime) {
    auto& known = hosts_[host];
    std::map<std::string, InstanceState> updated;
    for (const auto& [name, state] : instances) {
        InstanceState next = state;
        const auto before = known.find(name);
        next.seen_since_utime =
            before != known.end() && before->second.state == state.state ? before->second.seen_since_utime : now_utime;
        updated[name] = next;
    }
    known = std::move(updated);
}

const World::Heard* World::heard(const std::string& channel, const std::string& sensor) const {
    const auto found = heard_.find({channel, sensor});
    return found == heard_.end() ? nullptr : &found->second;
}

const std::map<std::string, InstanceState>* World::instances(const std::string& host) const {
    const auto found = hosts_.find(host);
    return found == hosts_.end() ? nullptr : &found->second;
}

std::optional<InstanceState> World::state_of(const InstanceRef& ref) const {
    const auto* on_host = instances(host_of(ref));
    if (on_host == nullptr) return std::nullopt;
    const auto found = on_host->find(ref.instance);
    if (found == on_host->end()) return std::nullopt;
    return found->second;
}

InstanceRef World::bound(const InstanceRef& ref, const Binding& binding) const {
    InstanceRef result = ref;
    if (!binding.empty()) {
        if (result.instance == "*") result.instance = binding.instance.instance;
        if (result.host == "*") result.host = binding.instance.host;
    }
    return result;
}

std::optional<int64_t> World::leaf_since(const Condition& leaf, const Binding& binding, int64_t now_utime) const {
    switch (leaf.kind) {
        case Condition::Kind::field: {
            const Heard* newest = heard(leaf.field.channel, leaf.field.sensor);
            if (newest == nullptr) return std::nullopt;
            const auto value = newest->newest.fields.find(leaf.field.field);
            if (value == newest->newest.fields.end()) return std::nullopt;  // a measurement without that load
            if (!compare(value->second, leaf.field.comparison, leaf.field.threshold)) return std::nullopt;
            return newest->utime;
        }
        case Condition::Kind::silence: {
            const Heard* newest = heard(leaf.silence.channel, leaf.silence.sensor);
            const int64_t since = (newest ? newest->utime : started_utime_) + leaf.silence.silent_us;
            if (now_utime < since) return std::nullopt;
            return since;
        }
        case Condition::Kind::state: {
            InstanceRef target = bound(leaf.state.target, binding);
            if (target.host.empty()) target.host = own_host_;
            const auto* on_host = instances(target.host);
            if (on_host == nullptr) return std::nullopt;
            const auto found = on_host->find(target.instance);
            // An instance that is not there is in no state: "is not ACTIVE" holds, "is FAILED" does not.
            if (found == on_host->end()) {
                return leaf.state.negated ? std::optional<int64_t>(now_utime) : std::nullopt;
            }
            if ((found->second.state == leaf.state.state) == leaf.state.negated) return std::nullopt;
            return found->second.seen_since_utime;
        }
        case Condition::Kind::all:
        case Condition::Kind::any: break;
    }
    return std::nullopt;
}

std::optional<int64_t> World::holds_since(const Condition& condition, const Binding& binding, int64_t now_utime) const {
    if (condition.kind != Condition::Kind::all && condition.kind != Condition::Kind::any) {
        return leaf_since(condition, binding, now_utime);
    }
    std::optional<int64_t> since;
    for (const auto& child : condition.children) {
        const auto child_since = holds_since(child, binding, now_utime);
        if (condition.kind == Condition::Kind::all) {
            if (!child_since) return std::nullopt;
            since = since ? std::max(*since, *child_since) : *child_since;  // all hold from the last to begin
        } else if (child_since) {
            since = since ? std::min(*since, *child_since) : *child_since;  // any holds from the first
        }
    }
    return since;
}

std::string World::explain(const Condition& condition, const Binding& binding, int64_t now_utime) const {
    switch (condition.kind) {
        case Condition::Kind::field: {
            const Heard* newest = heard(condition.field.channel, condition.field.sensor);
            const std::string name = condition.field.channel +
                                     (condition.field.sensor.empty() ? "" : "[" + condition.field.sensor + "]") + "." +
                                     condition.field.field;
            if (newest == nullptr) return name + " never heard";
            const auto value = newest->newest.fields.find(condition.field.field);
            if (value == newest->newest.fields.end()) return name + " absent from the newest message";
            return fmt::format("{} = {:g} ({} {:g})", name, value->second, comparison_text(condition.field.comparison),
                               condition.field.threshold);
        }
        case Condition::Kind::silence: {
            const Heard* newest = heard(condition.silence.channel, condition.silence.sensor);
            const std::string name = condition.silence.channel +
                                     (condition.silence.sensor.empty() ? "" : "[" + condition.silence.sensor + "]");
            const int64_t last = newest ? newest->utime : started_utime_;
            return fmt::format("{} silent {} ms{}", name, (now_utime - last) / 1000, newest ? "" : " (never heard)");
        }
        case Condition::Kind::state: {
            InstanceRef target = bound(condition.state.target, binding);
            const auto state = state_of(target);
            const std::string name = InstanceRef{target.instance, host_of(target)}.text();
            if (!state) return name + " not installed";
            std::string text = name + " is " + component_state_name(state->state);
            if (!state->error.empty()) text += " (" + state->error + ")";
            return text;
        }
        case Condition::Kind::all:
        case Condition::Kind::any: {
            std::string text;
            for (const auto& child : condition.children) {
                text += (text.empty() ? "" : condition.kind == Condition::Kind::all ? " and " : " or ") +
                        explain(child, binding, now_utime);
            }
            return text;
        }
    }
    return condition.text;
}

std::vector<Binding> World::matches(const Condition& condition) const {
    std::vector<Binding> found;
    if (condition.kind == Condition::Kind::state && condition.has_wildcard()) {
        const InstanceRef& pattern = condition.state.target;
        for (const auto& [host, instances] : hosts_) {
            const std::string wanted_host = pattern.host.empty() ? own_host_ : pattern.host;
            if (wanted_host != "*" && wanted_host != host) continue;
            for (const auto& [name, state] : instances) {
                if (pattern.instance == "*" || pattern.instance == name) found.push_back({{name, host}});
            }
        }
        return found;
    }
    for (const auto& child : condition.children) {
        auto more = matches(child);
        for (auto& binding : more) {
            if (std::find_if(found.begin(), found.end(), [&](const Binding& b) { return b.instance == binding.instance; }) ==
                found.end()) {
                found.push_back(binding);
            }
        }
    }
    return found;
}

}  // namespace diddy::adaptation
