#include "action_runner.hpp"

#include <fmt/format.h>

#include <utility>

namespace diddy::adaptation {
namespace {

std::string replaced(std::string text, const std::string& what, const std::string& with) {
    for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + with.size())) {
        text.replace(at, what.size(), with);
    }
    return text;
}

const char* kDryRun = "dry run: not sent";

}  // namespace

ActionRunner::ActionRunner(const AdaptationSettings& settings, const World& world, Outputs outputs)
    : settings_(settings), world_(world), outputs_(std::move(outputs)) {}

void ActionRunner::enqueue(Job job, int64_t now_wall_us) {
    jobs_.push_back(std::move(job));
    advance(now_wall_us);
}

InstanceRef ActionRunner::substituted(const InstanceRef& ref, const Binding& binding) const {
    InstanceRef result = ref;
    result.instance = replaced(replaced(result.instance, "{instance}", binding.instance.instance), "{host}",
                               binding.instance.host);
    result.host = replaced(replaced(result.host, "{instance}", binding.instance.instance), "{host}", binding.instance.host);
    if (result.host.empty()) result.host = world_.own_host();
    return result;
}

void ActionRunner::advance(int64_t now_wall_us) {
    while (!pending_ && !jobs_.empty()) {
        if (!step(now_wall_us)) return;
    }
}

void ActionRunner::report(const Job& job, const std::string& action, bool ok, const std::string& message) {
    if (outputs_.event) outputs_.event({job.utime, job.rule, job.observed, action, ok, message});
}

bool ActionRunner::send(const std::string& host, const std::string& verb, const std::string& component,
                        const std::string& path, const std::string& text, int64_t now_wall_us) {
    pending_text_ = text;
    if (settings_.dry_run) {
        finished(true, kDryRun);
        return true;
    }
    const int64_t id = outputs_.request(host, verb, component, path);
    pending_ = Pending{id, host, now_wall_us + settings_.request_timeout_ms * 1000};
    return false;
}

bool ActionRunner::step(int64_t now_wall_us) {
    Job& job = jobs_.front();
    if (next_action_ >= job.actions.size()) {
        jobs_.pop_front();
        next_action_ = 0;
        return true;
    }
    const Action& action = job.actions[next_action_];
    if (action.kind == Action::Kind::mode) return step_switch(job, now_wall_us);
    if (action.is_host_request()) {
        const InstanceRef target = substituted(action.target, job.binding);
        if (target.host.empty()) return false;  // the own host has not reported yet
        const std::string text = action.kind == Action::Kind::install
                                     ? fmt::format("install {}{}@{}", target.instance.empty() ? "" : target.instance + "=",
                                                   action.path, target.host)
                                     : fmt::format("{} {}", verb(action.kind), target.text());
        return send(target.host, verb(action.kind), target.instance, action.path, text, now_wall_us);
    }
    pending_text_ = action.text;
    switch (action.kind) {
        case Action::Kind::limit_power:
            if (!settings_.dry_run && outputs_.limit_power) outputs_.limit_power(action.percent, "adaptation: " + job.rule);
            finished(true, settings_.dry_run ? kDryRun : fmt::format("DIDDY_POWER_LIMIT {:g} %", action.percent));
            break;
        case Action::Kind::cancel_route:
            if (!settings_.dry_run && outputs_.cancel_route) outputs_.cancel_route();
            finished(true, settings_.dry_run ? kDryRun : "CANCEL sent on DIDDY_COMMAND");
            break;
        default: finished(true, "logged"); break;
    }
    return true;
}

bool ActionRunner::step_switch(Job& job, int64_t now_wall_us) {
    const Action& action = job.actions[next_action_];
    if (!switch_) {
        if (world_.own_host().empty()) return false;  // "" names the own host: wait until it has reported
        switch_.emplace();
        switch_->mode = action.mode;
        switch_->steps = plan_switch(settings_, *settings_.mode(action.mode), world_);
    }
    Switch& current = *switch_;
    if (current.next < current.steps.size()) {
        const Step& next = current.steps[current.next];
        return send(next.target.host, next.verb, next.target.instance, "",
                    "mode " + current.mode + ": " + next.text(), now_wall_us);
    }
    if (current.undoing) {
        report(job, "mode " + current.mode, false,
               "rolled back after: " + current.failure + (mode_.empty() ? "" : "; still in mode " + mode_));
    } else {
        const bool unchanged = current.steps.empty();
        mode_ = current.mode;
        report(job, "mode " + current.mode, true,
               unchanged ? "nothing to change: its instances already run, the others do not" : "now in mode " + mode_);
    }
    switch_.reset();
    ++next_action_;
    return true;
}

void ActionRunner::finished(bool ok, const std::string& message) {
    Job& job = jobs_.front();
    report(job, pending_text_, ok, message);
    if (!switch_) {
        ++next_action_;
        return;
    }
    Switch& current = *switch_;
    const Step done = current.steps[current.next];
    ++current.next;
    if (current.undoing) return;  // a failure while undoing is reported, and the undoing goes on
    if (ok) {
        current.done.push_back(done);
        return;
    }
    current.failure = done.text() + ": " + message;
    current.undoing = true;
    current.steps = undo(current.done);
    current.next = 0;
}

bool ActionRunner::on_reply(int64_t request_id, const std::string& host, bool ok, const std::string& message,
                            int64_t now_wall_us) {
    if (!pending_ || pending_->request_id != request_id || pending_->host != host) return false;
    pending_.reset();
    finished(ok, message);
    advance(now_wall_us);
    return true;
}

void ActionRunner::poll(int64_t now_wall_us) {
    if (pending_ && now_wall_us >= pending_->deadline_wall_us) {
        const std::string host = pending_->host;
        pending_.reset();
        finished(false, fmt::format("no reply from host {} within {} ms (request_timeout_ms): is it running?", host,
                                    settings_.request_timeout_ms));
    }
    advance(now_wall_us);
}

}  // namespace diddy::adaptation
