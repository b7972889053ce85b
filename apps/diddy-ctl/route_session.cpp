#include "route_session.hpp"

#include "wall_clock.hpp"

#include <diddy/channels.hpp>
#include <diddy/random_id.hpp>

namespace diddy::ctl {

namespace {

using SteadyClock = std::chrono::steady_clock;
constexpr auto kResendAfter = std::chrono::milliseconds(500);

}  // namespace

RouteSession::RouteSession(runtime::Bus& bus, int8_t action, double x, double y) : bus_(bus) {
    command_.utime = runtime::wall_utime();
    command_.action = action;
    command_.x = x;
    command_.y = y;
    command_.request_id = random_id();

    subscriptions_.push_back(bus_.subscribe<command_reply_t>(channel::command_reply, [this](const command_reply_t& reply) {
        if (reply.request_id != command_.request_id) return;  // another sender's command
        std::lock_guard lock(mutex_);
        for (const auto& known : answers_) {
            if (known.pathfinder == reply.pathfinder) return;  // its answer to the resend
        }
        answers_.push_back(reply);
        accepted_ = accepted_ || reply.accepted;
        changed_.notify_all();
    }));
    subscriptions_.push_back(bus_.subscribe<physical_state_t>(channel::physical_state, [this](const physical_state_t& state) {
        std::lock_guard lock(mutex_);
        if (!accepted_) return;
        if (!first_state_) first_state_ = state;
        const bool stopped = !state.has_destination && state.movement_state == physical_state_t::STOPPED;
        stopped_in_a_row_ = stopped ? stopped_in_a_row_ + 1 : 0;
        state_ = state;
        changed_.notify_all();
    }));
    subscriptions_.push_back(bus_.subscribe<ground_truth_t>(channel::ground_truth, [this](const ground_truth_t& truth) {
        std::lock_guard lock(mutex_);
        truth_ = truth;
    }));
}

RouteSession::~RouteSession() {
    for (auto id : subscriptions_) bus_.unsubscribe(id);
}

void RouteSession::send() { bus_.publish(channel::command, command_); }

std::vector<command_reply_t> RouteSession::answers(std::chrono::milliseconds timeout, std::chrono::milliseconds gather) {
    const auto sent_at = SteadyClock::now();
    std::unique_lock lock(mutex_);
    auto any = [&] { return !answers_.empty(); };
    if (!changed_.wait_until(lock, sent_at + std::min(timeout, std::chrono::milliseconds(kResendAfter)), any) &&
        timeout > kResendAfter) {
        lock.unlock();
        send();
        lock.lock();
        changed_.wait_until(lock, sent_at + timeout, any);
    }
    if (!answers_.empty()) {
        changed_.wait_until(lock, SteadyClock::now() + gather, [] { return false; });
    }
    return answers_;
}

std::optional<RouteSession::Arrival> RouteSession::wait_until_route_over(std::chrono::milliseconds within) {
    std::unique_lock lock(mutex_);
    if (!changed_.wait_for(lock, within, [&] { return stopped_in_a_row_ >= 2; })) {
        return std::nullopt;
    }
    return Arrival{*state_, first_state_, truth_};
}

}  // namespace diddy::ctl
