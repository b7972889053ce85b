#include "route_commands.hpp"

#include <diddy/channels.hpp>
#include <diddy/command_t.hpp>
#include <diddy/ground_truth_t.hpp>
#include <diddy/physical_state_t.hpp>

#include <nlohmann/json.hpp>

#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <iostream>
#include <mutex>
#include <optional>

namespace diddy::ctl {

namespace {

using SteadyClock = std::chrono::steady_clock;

// How close (per axis, m) a robot whose route is over must be to the request to count as
// there: the pathfinder's margin (0.10 m) plus the braking distance after it (0.08 m).
// Also what counts when diddy-ctl never saw the destination taken (the robot was there).
constexpr double kArrivedWithoutRouteM = 0.25;
// A goto the pathfinder has not shown within this time is sent once more (UDP may lose it).
constexpr auto kResendAfter = std::chrono::milliseconds(500);
constexpr auto kGiveUpTakingAfter = std::chrono::seconds(3);

int64_t wall_utime() {
    using namespace std::chrono;
    return duration_cast<microseconds>(system_clock::now().time_since_epoch()).count();
}

void publish_command(host::Bus& bus, int8_t action, double x, double y) {
    diddy::command_t command;
    command.utime = wall_utime();
    command.action = action;
    command.x = x;
    command.y = y;
    bus.publish(diddy::channel::command, command);
}

// Everything --wait watches, filled in on the bus thread.
struct RouteWatch {
    std::mutex mutex;
    std::condition_variable changed;
    std::optional<diddy::physical_state_t> first_state;  // the first after the command
    std::optional<diddy::physical_state_t> state;
    // STOPPED without a route in this many states in a row. The step that reaches the last
    // waypoint already says STOPPED (power 0, 0) while the robot still rolls; from the next
    // one on the pathfinder says BREAKING until its estimate is below its own threshold.
    int stopped_in_a_row = 0;
    std::optional<diddy::ground_truth_t> truth;
    bool taken = false;  // the pathfinder showed a route after the command
};

std::string position_text(double x, double y, double bearing) {
    char text[96];
    std::snprintf(text, sizeof text, "(%.3f, %.3f) bearing %.1f", x, y, bearing);
    return text;
}

}  // namespace

int run_cancel(host::Bus& bus) {
    publish_command(bus, diddy::command_t::CANCEL, 0.0, 0.0);
    std::cout << "sent cancel: the robot brakes and stops\n";
    return 0;
}

int run_goto(host::Bus& bus, const GotoRequest& request) {
    if (!std::isfinite(request.x) || !std::isfinite(request.y)) {
        std::cerr << "diddy-ctl: goto " << request.x << " " << request.y << ": give finite coordinates in metres\n";
        return 2;
    }
    const int8_t action = request.append ? diddy::command_t::APPEND : diddy::command_t::GOTO;
    RouteWatch watch;
    std::vector<host::Bus::SubscriptionId> subscriptions;
    if (request.wait) {
        subscriptions.push_back(bus.subscribe(diddy::channel::physical_state, [&](const std::string&, const void* data,
                                                                                   std::size_t size) {
            diddy::physical_state_t state;
            if (state.decode(data, 0, static_cast<int>(size)) < 0) return;
            std::lock_guard lock(watch.mutex);
            if (!watch.first_state) watch.first_state = state;
            // A GOTO shows as its destination; an APPEND only as some route (it queues behind).
            const bool shows_request = request.append || (state.dest_x == request.x && state.dest_y == request.y);
            watch.taken = watch.taken || (state.has_destination && shows_request);
            const bool stopped = !state.has_destination && state.movement_state == diddy::physical_state_t::STOPPED;
            watch.stopped_in_a_row = stopped ? watch.stopped_in_a_row + 1 : 0;
            watch.state = state;
            watch.changed.notify_all();
        }));
        subscriptions.push_back(bus.subscribe(diddy::channel::ground_truth, [&](const std::string&, const void* data,
                                                                                 std::size_t size) {
            diddy::ground_truth_t truth;
            if (truth.decode(data, 0, static_cast<int>(size)) < 0) return;
            std::lock_guard lock(watch.mutex);
            watch.truth = truth;
        }));
    }
    const auto sent_at = SteadyClock::now();
    publish_command(bus, action, request.x, request.y);
    const std::string what = std::string(request.append ? "waypoint" : "destination") + " (" +
                             std::to_string(request.x) + ", " + std::to_string(request.y) + ")";
    if (!request.wait) {
        std::cout << "sent " << what << "\n";
        return 0;
    }

    auto unsubscribe = [&] {
        for (auto id : subscriptions) bus.unsubscribe(id);
    };
    std::unique_lock lock(watch.mutex);
    bool resent = request.append;  // an APPEND is not idempotent: never sent twice
    auto there = [&] {
        return std::abs(watch.state->x - request.x) <= kArrivedWithoutRouteM &&
               std::abs(watch.state->y - request.y) <= kArrivedWithoutRouteM;
    };
    auto route_over = [&] {
        return watch.stopped_in_a_row >= 2 && (watch.taken || there());
    };
    while (!route_over()) {
        const auto now = SteadyClock::now();
        if (now - sent_at > request.within) {
            unsubscribe();
            std::cerr << "diddy-ctl: the robot did not arrive at " << what << " within "
                      << std::chrono::duration<double>(request.within).count() << " s\n";
            return 3;
        }
        if (!watch.taken) {
            if (!resent && now - sent_at > kResendAfter) {
                publish_command(bus, action, request.x, request.y);
                resent = true;
            }
            if (now - sent_at > kGiveUpTakingAfter) {
                unsubscribe();
                std::cerr << "diddy-ctl: no pathfinder took " << what
                          << (watch.state ? " (outside its arena? its log says why)"
                                          : " (nothing on DIDDY_PHYSICAL_STATE: is a pathfinder running?)")
                          << "\n";
                return 1;
            }
        }
        watch.changed.wait_for(lock, std::chrono::milliseconds(50));
    }
    if (!there()) {
        const std::string where = position_text(watch.state->x, watch.state->y, watch.state->bearing_deg);
        lock.unlock();
        unsubscribe();
        std::cerr << "diddy-ctl: the route ended at " << where << ", not at " << what
                  << ": was the waypoint refused? the pathfinder's log says why\n";
        return 1;
    }
    const auto wall_s = std::chrono::duration<double>(SteadyClock::now() - sent_at).count();
    const auto state = *watch.state;
    const double robot_s = watch.first_state ? (state.utime - watch.first_state->utime) / 1e6 : 0.0;
    const auto truth = watch.truth;
    lock.unlock();
    unsubscribe();

    const double estimate_error = std::hypot(state.x - request.x, state.y - request.y);
    if (request.json) {
        nlohmann::json out = {{"arrived", true},
                              {"destination", {request.x, request.y}},
                              {"robot_time_s", robot_s},
                              {"wall_time_s", wall_s},
                              {"estimate", {{"x", state.x}, {"y", state.y}, {"bearing_deg", state.bearing_deg}}},
                              {"estimate_distance_m", estimate_error}};
        if (truth) {
            out["truth"] = {{"x", truth->x}, {"y", truth->y}, {"bearing_deg", truth->bearing_deg}};
            out["truth_distance_m"] = std::hypot(truth->x - request.x, truth->y - request.y);
        }
        std::cout << out.dump(2) << "\n";
        return 0;
    }
    std::printf("arrived at %s in %.2f s of robot time (%.2f s wall)\n", what.c_str(), robot_s, wall_s);
    std::printf("  estimate: %s, %.3f m from the destination\n",
                position_text(state.x, state.y, state.bearing_deg).c_str(), estimate_error);
    if (truth) {
        std::printf("  true:     %s, %.3f m from the destination\n",
                    position_text(truth->x, truth->y, truth->bearing_deg).c_str(),
                    std::hypot(truth->x - request.x, truth->y - request.y));
    } else {
        std::printf("  true:     unknown (nothing on DIDDY_GROUND_TRUTH: no simulator)\n");
    }
    return 0;
}

}  // namespace diddy::ctl
