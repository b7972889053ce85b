#include "route_session.hpp"

#include "wall_clock.hpp"

#include <diddy/channels.hpp>
#include <diddy/random_id.hpp>
#include <diddy/robot_name.hpp>

namespace diddy::ctl {

namespace {

constexpr auto kResendAfter = std::chrono::milliseconds(500);
// Hosts publish their status every second: three missed in a row, and the host is asked.
constexpr auto kSilentAfter = std::chrono::seconds(3);
constexpr auto kLookEvery = std::chrono::milliseconds(250);  // for a silence, while waiting

}  // namespace

RouteSession::RouteSession(runtime::Bus& bus, const std::string& robot, int8_t action, double x, double y)
    : bus_(bus), command_channel_(channel::for_robot(channel::command, robot)) {
    command_.utime = runtime::wall_utime();
    command_.action = action;
    command_.x = x;
    command_.y = y;
    command_.request_id = random_id();

    subscriptions_.push_back(bus_.subscribe<command_reply_t>(
        channel::for_robot(channel::command_reply, robot), [this](const command_reply_t& reply) {
        if (reply.request_id != command_.request_id) return;  // another sender's command
        std::lock_guard lock(mutex_);
        for (const auto& known : answers_) {
            if (known.pathfinder == reply.pathfinder) return;  // its answer to the resend
        }
        answers_.push_back(reply);
        accepted_ = accepted_ || reply.accepted;
        changed_.notify_all();
    }));
    subscriptions_.push_back(bus_.subscribe<physical_state_t>(
        channel::for_robot(channel::physical_state, robot), [this](const physical_state_t& state) {
        std::lock_guard lock(mutex_);
        if (!accepted_) return;
        if (!first_state_) first_state_ = state;
        const bool stopped = !state.has_destination && state.movement_state == physical_state_t::STOPPED;
        stopped_in_a_row_ = stopped ? stopped_in_a_row_ + 1 : 0;
        // Only what wait() looks for: a wake-up per state (100 a second of robot time) would
        // cost a lockstep run a thread switch at every step.
        if (stopped_in_a_row_ == 2) {
            arrival_ = Arrival{state, first_state_, truth_};
            changed_.notify_all();
        } else if (robot_limit_ && !at_limit_ && !arrival_ &&
                   state.utime - first_state_->utime >= robot_limit_->count()) {
            at_limit_ = Arrival{state, first_state_, truth_};
            changed_.notify_all();
        }
    }));
    subscriptions_.push_back(bus_.subscribe<ground_truth_t>(
        channel::for_robot(channel::ground_truth, robot), [this](const ground_truth_t& truth) {
        std::lock_guard lock(mutex_);
        truth_ = truth;
    }));
    subscriptions_.push_back(bus_.subscribe<host_status_t>(
        channel::host_status, [this](const host_status_t& status) { on_host_status(status); }));
}

RouteSession::~RouteSession() {
    for (auto id : subscriptions_) bus_.unsubscribe(id);
}

void RouteSession::send() { bus_.publish(command_channel_, command_); }

std::vector<command_reply_t> RouteSession::answers(std::chrono::milliseconds timeout, std::chrono::milliseconds gather) {
    const auto deadline = SteadyClock::now() + timeout;
    std::unique_lock lock(mutex_);
    auto any = [&] { return !answers_.empty(); };
    while (!changed_.wait_until(lock, std::min(deadline, SteadyClock::now() + kResendAfter), any) &&
           SteadyClock::now() < deadline) {
        lock.unlock();
        send();
        lock.lock();
    }
    if (!answers_.empty()) {
        changed_.wait_until(lock, SteadyClock::now() + gather, [] { return false; });
    }
    return answers_;
}

void RouteSession::watch(const std::vector<FoundInstance>& components) {
    std::lock_guard lock(mutex_);
    for (const auto& component : components) {
        watched_[component.host].insert(component.status.name);
        heard_.emplace(component.host, SteadyClock::now());
    }
}

void RouteSession::on_host_status(const host_status_t& status) {
    std::lock_guard lock(mutex_);
    const auto watched = watched_.find(status.host);
    if (watched == watched_.end()) return;
    heard_[status.host] = SteadyClock::now();
    for (const std::string& name : watched->second) {
        bool active = false;
        for (const auto& component : status.components) {
            active = active || (component.name == name && component.state == component_status_t::ACTIVE);
        }
        if (!active) {
            changed_hosts_.insert(status.host);
            changed_.notify_all();
        }
    }
}

void RouteSession::limit_robot_time(std::chrono::microseconds limit) {
    std::lock_guard lock(mutex_);
    robot_limit_ = limit;
}

void RouteSession::clear(const std::string& host) {
    std::lock_guard lock(mutex_);
    changed_hosts_.erase(host);
    heard_[host] = SteadyClock::now();
}

RouteSession::Outcome RouteSession::wait(SteadyClock::time_point deadline) {
    std::unique_lock lock(mutex_);
    for (;;) {
        if (arrival_) return {Outcome::Kind::route_over, arrival_, ""};
        if (at_limit_) return {Outcome::Kind::robot_time_over, at_limit_, ""};
        if (!changed_hosts_.empty()) return {Outcome::Kind::host_changed, std::nullopt, *changed_hosts_.begin()};
        const auto now = SteadyClock::now();
        for (const auto& [host, heard] : heard_) {
            if (now - heard > kSilentAfter) return {Outcome::Kind::host_changed, std::nullopt, host};
        }
        if (now >= deadline) return {};
        changed_.wait_until(lock, std::min(deadline, now + kLookEvery));
    }
}

}  // namespace diddy::ctl
