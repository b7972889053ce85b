#pragma once
// One route command as diddy-ctl sees it through: sends it on DIDDY_COMMAND, collects every
// pathfinder's answer on DIDDY_COMMAND_REPLY, and (for goto --wait) watches
// DIDDY_PHYSICAL_STATE, DIDDY_GROUND_TRUTH where a simulator publishes it, and the hosts'
// statuses (DIDDY_HOST_STATUS) until the route is over or what drives it went away.
// Everything is watched from before the command goes out, and states count only after the
// answer, so an idle robot's old states never look like the end of this route.

#include "bus.hpp"
#include "instance_lookup.hpp"

#include <diddy/command_reply_t.hpp>
#include <diddy/command_t.hpp>
#include <diddy/ground_truth_t.hpp>
#include <diddy/host_status_t.hpp>
#include <diddy/physical_state_t.hpp>

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace diddy::ctl {

class RouteSession {
public:
    using SteadyClock = std::chrono::steady_clock;

    // robot: whose channels it commands and watches ("" for the robot with no name).
    RouteSession(runtime::Bus& bus, const std::string& robot, int8_t action, double x, double y);
    ~RouteSession();
    RouteSession(const RouteSession&) = delete;
    RouteSession& operator=(const RouteSession&) = delete;

    void send();
    int64_t request_id() const { return command_.request_id; }

    // Every answer that came within `timeout`: after the first, the others' for `gather`
    // more. Sends again every 500 ms without one (UDP may lose the command or the answer,
    // and under a fast simulation's traffic it loses more than one; a pathfinder answers a
    // resend of the same request_id again without doing it twice).
    std::vector<command_reply_t> answers(std::chrono::milliseconds timeout, std::chrono::milliseconds gather);

    // From now on, wake wait() when a status of one of these components' hosts shows one of
    // them not ACTIVE (or gone), or when such a host has published no status for 3 s.
    void watch(const std::vector<FoundInstance>& components);

    struct Arrival {
        physical_state_t state;                     // the last estimate (with the pathfinder's claim)
        std::optional<physical_state_t> first;      // the first after the answer
        std::optional<ground_truth_t> truth;        // the true pose, with a simulator
    };
    struct Outcome {
        enum class Kind { route_over, host_changed, timed_out, robot_time_over } kind = Kind::timed_out;
        std::optional<Arrival> arrival;  // route_over; robot_time_over: the state at the limit
        std::string host;                // host_changed: whose status to look at again
    };
    // From now on, wake wait() once the states after the answer span `limit` of robot time
    // (their utime) and the route is not over.
    void limit_robot_time(std::chrono::microseconds limit);

    // Until the route is over (STOPPED without a route in two states in a row after the
    // answer), a watched host changed or fell silent, the robot time's limit, or `deadline`.
    Outcome wait(SteadyClock::time_point deadline);
    // The host's components were found ACTIVE after all (a reload passes through other
    // states): wake for it again only on its next change.
    void clear(const std::string& host);

private:
    void on_host_status(const host_status_t& status);

    runtime::Bus& bus_;
    const std::string command_channel_;
    command_t command_;
    std::vector<runtime::Bus::SubscriptionId> subscriptions_;
    std::mutex mutex_;
    std::condition_variable changed_;
    std::vector<command_reply_t> answers_;
    bool accepted_ = false;  // an accepting answer came: from now on states count
    std::optional<physical_state_t> first_state_;
    // The step that reaches the last waypoint already says STOPPED (power 0, 0) while the
    // robot still rolls; from the next one on the pathfinder says BREAKING until its estimate
    // is below its own threshold. Two in a row is the end.
    int stopped_in_a_row_ = 0;
    std::optional<ground_truth_t> truth_;
    // Taken when the route is seen over (the second stopped state in a row), not when wait()
    // wakes: the robot's clock may run on meanwhile (lockstep), and the report is of that moment.
    std::optional<Arrival> arrival_;
    std::optional<std::chrono::microseconds> robot_limit_;
    std::optional<Arrival> at_limit_;  // the state that reached robot_limit_ (the route not over)
    std::map<std::string, std::set<std::string>> watched_;     // host -> component names
    std::map<std::string, SteadyClock::time_point> heard_;     // host -> its last status
    std::set<std::string> changed_hosts_;                      // a watched component not ACTIVE
};

}  // namespace diddy::ctl
