#include "adaptation_engine.hpp"

#include "mode_plan.hpp"

#include <fmt/format.h>

#include <set>
#include <utility>

namespace diddy::adaptation {
namespace {

// What was observed, and for how long it held when the rule has a hold: "... (held 2000 ms)".
std::string held(const std::string& observed, int64_t hold_us) {
    return hold_us > 0 ? observed + " (held " + std::to_string(hold_us / 1000) + " ms)" : observed;
}

// "restart-failed {robot@sim}": one match of a "*" rule; the rule's own name for one without.
std::string match_name(const Rule& rule, const std::string& key) {
    return key.empty() ? rule.name : rule.name + " {" + key + "}";
}

}  // namespace

AdaptationEngine::AdaptationEngine(AdaptationSettings settings, std::string self, int64_t started_utime,
                                   Outputs outputs)
    : settings_(std::move(settings)),
      self_(std::move(self)),
      world_(started_utime),
      outputs_(std::move(outputs)),
      runner_(settings_, world_, Outputs{outputs_.request, outputs_.limit_power, outputs_.cancel_route,
                                         [this](const Event& event) { record(event); }}) {}

void AdaptationEngine::record(const Event& event) {
    recent_.push_back(event);
    while (recent_.size() > kRecentEvents) recent_.pop_front();
    if (outputs_.event) outputs_.event(event);
}

void AdaptationEngine::start(int64_t now_wall_us) {
    if (settings_.initial_mode.empty()) return;
    Action action;
    action.kind = Action::Kind::mode;
    action.mode = settings_.initial_mode;
    action.text = "mode " + settings_.initial_mode;
    runner_.enqueue({"initial_mode", "the adaptation started", 0, {action}, {}}, now_wall_us);
}

void AdaptationEngine::observe(const std::string& channel, const Observation& observation, int64_t heard_utime,
                               int64_t now_utime, int64_t now_wall_us) {
    world_.observe(channel, observation, heard_utime);
    evaluate(now_utime, now_wall_us);
}

void AdaptationEngine::host_status(const std::string& host, bool own,
                                   const std::map<std::string, InstanceState>& instances, int64_t now_utime,
                                   int64_t now_wall_us) {
    if (own && world_.own_host().empty()) world_.set_own_host(host);
    world_.host_status(host, instances, now_utime);
    evaluate(now_utime, now_wall_us);
    runner_.poll(now_wall_us);  // a job may have waited for the own host
}

void AdaptationEngine::on_reply(int64_t request_id, const std::string& host, bool ok, const std::string& message,
                                int64_t now_wall_us) {
    runner_.on_reply(request_id, host, ok, message, now_wall_us);
}

void AdaptationEngine::tick(int64_t now_utime, int64_t now_wall_us) {
    evaluate(now_utime, now_wall_us);
    runner_.poll(now_wall_us);
}

void AdaptationEngine::evaluate(int64_t now_utime, int64_t now_wall_us) {
    for (std::size_t index = 0; index < settings_.rules.size(); ++index) {
        const Rule& rule = settings_.rules[index];
        std::vector<Binding> bindings;
        if (rule.when.has_wildcard()) {
            for (const auto& binding : world_.matches(rule.when)) {
                const bool itself = binding.instance.instance == self_ && binding.instance.host == world_.own_host();
                if (!itself) bindings.push_back(binding);
            }
        } else {
            bindings.push_back({});
        }
        for (const auto& binding : bindings) {
            const std::string key = binding.empty() ? "" : binding.instance.text();
            RuleTracker& tracker = trackers_.try_emplace({index, key}, Tracked{binding, RuleTracker(rule)}).first->second.tracker;
            const auto holds = world_.holds_since(rule.when, binding, now_utime);
            const auto clears = rule.clear_when ? world_.holds_since(*rule.clear_when, binding, now_utime) : std::nullopt;
            const Transition transition = tracker.update(holds, clears, now_utime);
            const std::string name = match_name(rule, key);
            switch (transition.kind) {
                case Transition::Kind::none: break;
                case Transition::Kind::fire:
                    runner_.enqueue({name, held(world_.explain(rule.when, binding, now_utime), rule.hold_us),
                                     transition.utime, rule.actions, binding},
                                    now_wall_us);
                    break;
                case Transition::Kind::clear:
                    if (!rule.clear_actions.empty()) {
                        const Condition& cleared = rule.clear_when ? *rule.clear_when : rule.when;
                        const std::string observed = held(world_.explain(cleared, binding, now_utime), rule.clear_hold_us);
                        runner_.enqueue({name, "cleared: " + observed, transition.utime, rule.clear_actions, binding},
                                        now_wall_us);
                    }
                    break;
                case Transition::Kind::limit_reached:
                    record({transition.utime, name, world_.explain(rule.when, binding, now_utime), "none", false,
                            fmt::format("limit reached: fired {} times within {:g} s (max_fires, per_s); left as it "
                                        "is until the window has passed",
                                        rule.max_fires, static_cast<double>(rule.window_us) / 1e6)});
                    break;
            }
        }
    }
}

std::vector<RuleStatus> AdaptationEngine::rule_statuses(int64_t now_utime) const {
    std::vector<RuleStatus> statuses;
    for (std::size_t index = 0; index < settings_.rules.size(); ++index) {
        const Rule& rule = settings_.rules[index];
        bool any = false;
        for (const auto& [key, tracked] : trackers_) {
            if (key.first != index) continue;
            any = true;
            const RuleTracker& tracker = tracked.tracker;
            statuses.push_back({match_name(rule, key.second),
                                rule_state_name(tracker.state()), tracker.state_since(), tracker.fired(),
                                world_.explain(rule.when, tracked.binding, now_utime)});
        }
        if (!any) {
            statuses.push_back({rule.name, "armed", 0, 0,
                                rule.when.has_wildcard() ? "nothing matches yet" : world_.explain(rule.when, {}, now_utime)});
        }
    }
    return statuses;
}

void AdaptationEngine::for_each_named(const std::function<void(const InstanceRef&, const std::string&)>& visit) const {
    auto named = [&](const InstanceRef& ref, const std::string& who) {
        if (ref.instance == "*" || ref.host == "*" || ref.text().find('{') != std::string::npos) return;
        visit(ref, who);
    };
    for (const auto& mode : settings_.modes) {
        for (const auto& ref : mode.instances) named(ref, "mode '" + mode.name + "'");
    }
    for (const auto& rule : settings_.rules) {
        for (const auto* actions : {&rule.actions, &rule.clear_actions}) {
            for (const auto& action : *actions) {
                if (action.is_host_request() && action.kind != Action::Kind::install) {
                    named(action.target, "rule '" + rule.name + "'");
                }
            }
        }
    }
}

std::string AdaptationEngine::unknown_instances(const std::string& host) const {
    const auto* instances = world_.instances(host);
    if (instances == nullptr) return "";
    // An instance that an install action makes is not there before it runs.
    std::set<std::string> installed;
    for (const auto& rule : settings_.rules) {
        for (const auto* actions : {&rule.actions, &rule.clear_actions}) {
            for (const auto& action : *actions) {
                if (action.kind == Action::Kind::install && world_.host_of(action.target) == host) {
                    installed.insert(action.target.instance);
                }
            }
        }
    }
    std::set<std::string> problems;
    for_each_named([&](const InstanceRef& ref, const std::string& who) {
        if (world_.host_of(ref) != host) return;
        // Named with its host, the parser could not know it for the adaptation itself.
        if (ref.instance == self_ && host == world_.own_host()) {
            problems.insert(who + " names " + ref.text() + ", the adaptation component itself: it must not "
                            "change its own life-cycle (a switch or a stop would end it mid-way); leave it out");
            return;
        }
        if (instances->count(ref.instance) || installed.count(ref.instance)) return;
        std::string names;
        for (const auto& [name, state] : *instances) names += (names.empty() ? "" : ", ") + name;
        problems.insert(who + " names '" + ref.instance + "', which host '" + host + "' does not have (it has: " +
                        names + "); fix the name in the config, or load it there before the adaptation starts");
    });
    std::string text;
    for (const auto& problem : problems) text += (text.empty() ? "" : "; ") + problem;
    return text;
}

std::string AdaptationEngine::unreported_hosts(int64_t waited_ms) const {
    if (waited_ms < settings_.host_wait_ms) return "";
    std::set<std::string> problems;
    for_each_named([&](const InstanceRef& ref, const std::string& who) {
        const std::string host = world_.host_of(ref);
        if (host.empty()) {
            problems.insert("its own host has not reported on DIDDY_HOST_STATUS");
        } else if (world_.instances(host) == nullptr) {
            problems.insert(who + " names host '" + host + "', which has not reported: is it running, is its name right?");
        }
    });
    std::string text;
    for (const auto& problem : problems) text += (text.empty() ? "" : "; ") + problem;
    return text;
}

}  // namespace diddy::adaptation
