#pragma once
// The adaptation's logic, free of the bus: it is fed what the bus brings (observations, host
// statuses, replies) and the time, judges every rule against the World, and hands what
// fires to the ActionRunner. A rule whose condition names every instance ("* is FAILED")
// runs once per instance it matches, each with its own tracker.

#include "action_runner.hpp"
#include "rule_tracker.hpp"
#include "rules.hpp"
#include "world.hpp"

#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace diddy::adaptation {

struct RuleStatus {
    std::string rule;      // "name", or "name {instance@host}" for one match of a "*"
    std::string state;
    int64_t since_utime = 0;
    int fired = 0;
    std::string detail;    // what its condition sees now
};

class AdaptationEngine {
public:
    static constexpr std::size_t kRecentEvents = 10;

    // self: the instance name of the adaptation component, which its "*" rules never match.
    AdaptationEngine(AdaptationSettings settings, std::string self, int64_t started_utime, Outputs outputs);

    // Switches to the initial mode, if there is one, once the own host is known.
    void start(int64_t now_wall_us);

    void observe(const std::string& channel, const Observation& observation, int64_t heard_utime, int64_t now_utime,
                 int64_t now_wall_us);
    // own: this status is of the host the adaptation runs in.
    void host_status(const std::string& host, bool own, const std::map<std::string, InstanceState>& instances,
                     int64_t now_utime, int64_t now_wall_us);
    void on_reply(int64_t request_id, const std::string& host, bool ok, const std::string& message,
                  int64_t now_wall_us);
    // The periodic check: holds that end by the clock (silences, hold times), request timeouts.
    void tick(int64_t now_utime, int64_t now_wall_us);
    void poll(int64_t now_wall_us) { runner_.poll(now_wall_us); }

    const AdaptationSettings& settings() const { return settings_; }
    const World& world() const { return world_; }
    std::vector<RuleStatus> rule_statuses(int64_t now_utime) const;
    const std::deque<Event>& recent() const { return recent_; }
    const std::string& mode() const { return runner_.mode(); }
    bool busy() const { return runner_.busy(); }
    // What the rules and modes name on `host` that its status does not list (an instance an
    // install action makes excepted); "" when all is there or the host has not reported.
    // Judged at the host's first report: later, rules may uninstall what they name.
    std::string unknown_instances(const std::string& host) const;
    // The hosts the rules and modes name that have not reported after host_wait_ms; "" for none.
    std::string unreported_hosts(int64_t waited_ms) const;

private:
    // Every instance a mode or a host-request action names one by one, with who names it.
    void for_each_named(const std::function<void(const InstanceRef&, const std::string&)>& visit) const;
    void evaluate(int64_t now_utime, int64_t now_wall_us);
    void record(const Event& event);

    AdaptationSettings settings_;
    std::string self_;
    World world_;
    Outputs outputs_;
    ActionRunner runner_;
    struct Tracked {
        Binding binding;  // what the rule's "*" matched; empty for a rule without one
        RuleTracker tracker;
    };
    std::map<std::pair<std::size_t, std::string>, Tracked> trackers_;  // by rule, then match ("" for none)
    std::deque<Event> recent_;
};

}  // namespace diddy::adaptation
