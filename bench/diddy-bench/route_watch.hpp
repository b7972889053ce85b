#pragma once
// Sends the robot a GOTO on DIDDY_COMMAND and watches it go, the way `diddy-ctl goto X Y
// --wait` does: taken once the pathfinder's physical state shows the destination, arrived
// once it then shows no destination, STOPPED and a velocity of about 0. Also keeps the last
// true pose (DIDDY_GROUND_TRUTH) to tell how far from the destination the robot really is.

#include "bus.hpp"

#include <diddy/ground_truth_t.hpp>
#include <diddy/physical_state_t.hpp>

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <vector>

namespace diddy::bench {

class RouteWatch {
public:
    RouteWatch(runtime::Bus& bus, double x, double y);  // subscribes; send_goto() sends
    ~RouteWatch();                                   // unsubscribes
    RouteWatch(const RouteWatch&) = delete;
    RouteWatch& operator=(const RouteWatch&) = delete;

    // Publishes the GOTO; the next physical state is the first of the route.
    void send_goto();

    // Wait until the pathfinder shows the destination (sending the GOTO once more after
    // 500 ms: UDP may lose it), then until the route is over. Throw BenchError on timeout.
    void wait_until_taken(std::chrono::milliseconds timeout);
    void wait_until_arrived(std::chrono::milliseconds timeout);

    struct Snapshot {
        std::chrono::steady_clock::time_point sent_at{};  // the first send_goto()
        std::optional<diddy::physical_state_t> first;    // the first state after it
        std::optional<diddy::physical_state_t> last;
        std::optional<diddy::ground_truth_t> truth;      // the newest
        // The state that showed the route over, when it came, and the true pose then.
        std::optional<diddy::physical_state_t> arrival;
        std::chrono::steady_clock::time_point arrived_at{};
        std::optional<diddy::ground_truth_t> truth_at_arrival;
    };
    Snapshot snapshot();

private:
    void on_state(const diddy::physical_state_t& state);
    bool arrived() const;

    runtime::Bus& bus_;
    const double x_, y_;
    std::vector<runtime::Bus::SubscriptionId> subscriptions_;
    std::mutex mutex_;
    std::condition_variable changed_;
    bool sent_ = false, resent_ = false, taken_ = false;
    Snapshot seen_;
};

}  // namespace diddy::bench
