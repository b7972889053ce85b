#include "route_watch.hpp"

#include "bench_setup.hpp"

#include <diddy/channels.hpp>
#include <diddy/command_t.hpp>

#include <algorithm>
#include <cmath>

namespace diddy::bench {

namespace {

constexpr auto kResendAfter = std::chrono::milliseconds(500);  // as diddy-ctl's

template <class Message>
std::optional<Message> decoded(const void* data, std::size_t size) {
    Message message;
    if (message.decode(data, 0, static_cast<int>(size)) < 0) return std::nullopt;
    return message;
}

}  // namespace

RouteWatch::RouteWatch(runtime::Bus& bus, double x, double y) : bus_(bus), x_(x), y_(y) {
    subscriptions_.push_back(
        bus_.subscribe(diddy::channel::physical_state, [this](const std::string&, const void* data, std::size_t size) {
            if (auto state = decoded<diddy::physical_state_t>(data, size)) on_state(*state);
        }));
    subscriptions_.push_back(
        bus_.subscribe(diddy::channel::ground_truth, [this](const std::string&, const void* data, std::size_t size) {
            if (auto truth = decoded<diddy::ground_truth_t>(data, size)) {
                std::lock_guard lock(mutex_);
                seen_.truth = *truth;
            }
        }));
}

RouteWatch::~RouteWatch() {
    for (auto id : subscriptions_) bus_.unsubscribe(id);
}

void RouteWatch::on_state(const diddy::physical_state_t& state) {
    std::lock_guard lock(mutex_);
    if (sent_ && !seen_.first) seen_.first = state;
    taken_ = taken_ || (sent_ && state.has_destination && state.dest_x == x_ && state.dest_y == y_);
    seen_.last = state;
    if (!seen_.arrival && arrived()) {
        seen_.arrival = state;
        seen_.arrived_at = std::chrono::steady_clock::now();
        seen_.truth_at_arrival = seen_.truth;
    }
    changed_.notify_all();
}

void RouteWatch::send_goto() {
    diddy::command_t command{};
    command.utime = std::chrono::duration_cast<std::chrono::microseconds>(
                        std::chrono::system_clock::now().time_since_epoch()).count();  // as diddy-ctl's: wall time
    command.action = diddy::command_t::GOTO;
    command.x = x_;
    command.y = y_;
    {
        std::lock_guard lock(mutex_);
        if (!sent_) {
            sent_ = true;
            seen_.sent_at = std::chrono::steady_clock::now();
        }
    }
    bus_.publish(diddy::channel::command, command);
}

bool RouteWatch::arrived() const {
    if (!taken_ || !seen_.last || seen_.last->has_destination) return false;
    return seen_.last->movement_state == diddy::physical_state_t::STOPPED && std::abs(seen_.last->velocity) < 1e-3;
}

void RouteWatch::wait_until_taken(std::chrono::milliseconds timeout) {
    std::unique_lock lock(mutex_);
    const auto deadline = seen_.sent_at + timeout;
    while (!taken_) {
        const auto now = std::chrono::steady_clock::now();
        if (now > deadline) {
            throw BenchError("the pathfinder did not take the GOTO within " + std::to_string(timeout.count()) +
                             " ms" + (seen_.last ? "" : " (nothing on DIDDY_PHYSICAL_STATE)") + "; see the host log");
        }
        if (!resent_ && now - seen_.sent_at > kResendAfter) {
            resent_ = true;
            lock.unlock();
            send_goto();
            lock.lock();
            continue;
        }
        changed_.wait_for(lock, std::chrono::milliseconds(50));
    }
}

void RouteWatch::wait_until_arrived(std::chrono::milliseconds timeout) {
    wait_until_taken(std::min<std::chrono::milliseconds>(timeout, std::chrono::seconds(3)));
    std::unique_lock lock(mutex_);
    if (!changed_.wait_until(lock, seen_.sent_at + timeout, [this] { return seen_.arrival.has_value(); })) {
        throw BenchError("the robot did not arrive within " + std::to_string(timeout.count() / 1000) + " s");
    }
}

RouteWatch::Snapshot RouteWatch::snapshot() {
    std::lock_guard lock(mutex_);
    return seen_;
}

}  // namespace diddy::bench
