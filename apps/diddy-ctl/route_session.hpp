#pragma once
// One route command as diddy-ctl sees it through: sends it on DIDDY_COMMAND, collects every
// pathfinder's answer on DIDDY_COMMAND_REPLY, and (for goto --wait) watches
// DIDDY_PHYSICAL_STATE, and DIDDY_GROUND_TRUTH where a simulator publishes it, until the
// robot has arrived. Everything is watched from before the command goes out, and states
// count only after the answer, so an idle robot's old states never look like an arrival.

#include "bus.hpp"

#include <diddy/command_reply_t.hpp>
#include <diddy/command_t.hpp>
#include <diddy/ground_truth_t.hpp>
#include <diddy/physical_state_t.hpp>

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <vector>

namespace diddy::ctl {

class RouteSession {
public:
    RouteSession(runtime::Bus& bus, int8_t action, double x, double y);
    ~RouteSession();
    RouteSession(const RouteSession&) = delete;
    RouteSession& operator=(const RouteSession&) = delete;

    void send();

    // Every answer that came within `timeout`: after the first, the others' for `gather`
    // more. Sends once more after 500 ms without one (UDP may lose it; a pathfinder answers
    // a resend of the same request_id without doing it twice).
    std::vector<command_reply_t> answers(std::chrono::milliseconds timeout, std::chrono::milliseconds gather);

    struct Arrival {
        physical_state_t state;                     // the last estimate
        std::optional<physical_state_t> first;      // the first after the answer
        std::optional<ground_truth_t> truth;        // the true pose, with a simulator
    };
    // Waits until the route is over (STOPPED without a route in two states in a row after
    // the answer); nullopt when `within` passed first.
    std::optional<Arrival> wait_until_route_over(std::chrono::milliseconds within);

private:
    runtime::Bus& bus_;
    command_t command_;
    std::vector<runtime::Bus::SubscriptionId> subscriptions_;
    std::mutex mutex_;
    std::condition_variable changed_;
    std::vector<command_reply_t> answers_;
    bool accepted_ = false;  // an accepting answer came: from now on states count
    std::optional<physical_state_t> first_state_;
    std::optional<physical_state_t> state_;
    // The step that reaches the last waypoint already says STOPPED (power 0, 0) while the
    // robot still rolls; from the next one on the pathfinder says BREAKING until its estimate
    // is below its own threshold. Two in a row is the end.
    int stopped_in_a_row_ = 0;
    std::optional<ground_truth_t> truth_;
};

}  // namespace diddy::ctl
