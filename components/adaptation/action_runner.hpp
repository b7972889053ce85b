#pragma once
// Carries out what the rules decided, one step at a time and in order: a host request is sent
// and its reply awaited (or its timeout) before the next step, so a mode switch stops before
// it starts and can undo what it did when a step fails. Every step ends in an Event (the rule,
// what was observed, the action, the host's reply). In a dry run nothing is sent and every
// step is reported as what would have been done.
//
// Free of the bus: the component hands it the means to send and to publish (Outputs) and
// feeds it the replies and the time.

#include "mode_plan.hpp"
#include "rules.hpp"
#include "world.hpp"

#include <cstdint>
#include <deque>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace diddy::adaptation {

struct Event {
    int64_t utime = 0;     // when the rule fired or cleared (the end of its hold)
    std::string rule;
    std::string observed;
    std::string action;    // e.g. "stop magnetometer@sim", "mode degraded"
    bool ok = true;
    std::string message;   // the host's reply, or what happened
};

struct Outputs {
    // Sends a host request; returns its request id.
    std::function<int64_t(const std::string& host, const std::string& verb, const std::string& component,
                          const std::string& path)>
        request;
    std::function<void(double percent, const std::string& source)> limit_power;
    std::function<void()> cancel_route;
    std::function<void(const Event&)> event;
};

// The actions of one fire or clear.
struct Job {
    std::string rule;
    std::string observed;
    int64_t utime = 0;
    std::vector<Action> actions;
    Binding binding;
};

class ActionRunner {
public:
    ActionRunner(const AdaptationSettings& settings, const World& world, Outputs outputs);

    void enqueue(Job job, int64_t now_wall_us);
    // A reply on DIDDY_HOST_REPLY; false when it answers none of ours.
    bool on_reply(int64_t request_id, const std::string& host, bool ok, const std::string& message, int64_t now_wall_us);
    // Times out a request that had no reply; goes on when the own host became known.
    void poll(int64_t now_wall_us);

    bool busy() const { return !jobs_.empty(); }
    const std::string& mode() const { return mode_; }

private:
    struct Pending {
        int64_t request_id = 0;
        std::string host;
        int64_t deadline_wall_us = 0;
    };
    // A mode switch under way.
    struct Switch {
        std::string mode;
        std::vector<Step> steps;
        std::size_t next = 0;
        std::vector<Step> done;
        bool undoing = false;
        std::string failure;
    };

    void advance(int64_t now_wall_us);
    // One step of the current job; false when it waits (for a reply or for the own host).
    bool step(int64_t now_wall_us);
    bool step_switch(Job& job, int64_t now_wall_us);
    bool send(const std::string& host, const std::string& verb, const std::string& component,
              const std::string& path, const std::string& text, int64_t now_wall_us);
    void finished(bool ok, const std::string& message);
    void report(const Job& job, const std::string& action, bool ok, const std::string& message);
    InstanceRef substituted(const InstanceRef& ref, const Binding& binding) const;

    const AdaptationSettings& settings_;
    const World& world_;
    Outputs outputs_;
    std::deque<Job> jobs_;
    std::size_t next_action_ = 0;
    std::optional<Switch> switch_;
    std::optional<Pending> pending_;
    std::string pending_text_;
    std::string mode_;
};

}  // namespace diddy::adaptation
