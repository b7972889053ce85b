#include "traffic_command.hpp"

#include "ask.hpp"
#include "exit_codes.hpp"
#include "output.hpp"

#include <diddy/channels.hpp>
#include <diddy/physical_state_t.hpp>
#include <diddy/random_id.hpp>
#include <diddy/robot_name.hpp>
#include <diddy/traffic_reply_t.hpp>
#include <diddy/traffic_request_t.hpp>
#include <diddy/traffic_status_t.hpp>
#include <diddy/traffic_state_name.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <condition_variable>
#include <cstdio>
#include <iostream>
#include <mutex>

namespace diddy::ctl {
namespace {

nlohmann::json to_json(const traffic_status_t& status) {
    nlohmann::json robots = nlohmann::json::array();
    for (const auto& robot : status.robots) {
        robots.push_back({{"name", robot.name}, {"state", traffic_state_name(robot.state)}, {"node", robot.node},
                          {"goal", robot.goal}, {"move_id", robot.move_id}, {"held_by", robot.held_by},
                          {"held_s", robot.held_s}, {"longest_hold_s", robot.longest_hold_s},
                          {"message", robot.message}});
    }
    return {{"traffic", status.traffic}, {"lanes", status.lanes}, {"deadlock_free_up_to", status.deadlock_free_up_to},
            {"recovering", static_cast<bool>(status.recovering)}, {"moves", status.moves},
            {"arrivals", status.arrivals}, {"deadlocks", status.deadlocks}, {"robots", robots}};
}

}  // namespace

int run_move_command(runtime::Bus& bus, const MoveRequest& request) {
    if (request.robot.empty()) {
        std::cerr << "diddy-ctl: move needs --robot NAME (or DIDDY_ROBOT): the traffic component drives named "
                     "robots (diddy-ctl traffic lists them)\n";
        return 2;
    }
    traffic_request_t message{};
    message.request_id = random_id();
    message.robot = request.robot;
    message.action = request.cancel ? traffic_request_t::CANCEL : traffic_request_t::MOVE;
    message.place = request.place;
    if (request.point) std::tie(message.x, message.y) = *request.point;
    // Listen for the arrival before the move can start: a short move may arrive at once.
    std::mutex mutex;
    std::condition_variable arrived;
    std::optional<physical_state_t> arrival;
    const auto watch = bus.subscribe<physical_state_t>(
        channel::for_robot(channel::physical_state, request.robot), [&](const physical_state_t& state) {
            if (state.arrival_request_id != message.request_id || state.arrival == physical_state_t::ARRIVAL_NONE) return;
            std::lock_guard lock(mutex);
            if (!arrival) arrival = state;
            arrived.notify_all();
        });
    const auto started = std::chrono::steady_clock::now();
    const auto reply = first<traffic_reply_t>(
        bus, channel::traffic_reply, request.timeout,
        [&](const traffic_reply_t& candidate) { return candidate.request_id == message.request_id; },
        [&] { bus.publish(channel::traffic_request, message); });
    if (!reply) {
        bus.unsubscribe(watch);
        std::cerr << "diddy-ctl: no traffic component answered on " << channel::traffic_reply << " within "
                  << seconds_text(request.timeout) << "; is one running (diddy-ctl list), on the same --lcm-url?\n";
        return kNoAnswer;
    }
    if (!reply->accepted || !request.wait || request.cancel) {
        bus.unsubscribe(watch);
        if (request.json) {
            std::cout << json_text({{"accepted", static_cast<bool>(reply->accepted)}, {"message", reply->message},
                                    {"robot", reply->robot}, {"goal", reply->goal}, {"route_m", reply->route_m},
                                    {"request_id", message.request_id}})
                      << "\n";
        } else {
            (reply->accepted ? std::cout : std::cerr) << (reply->accepted ? "" : "diddy-ctl: ") << reply->message << "\n";
        }
        return reply->accepted ? 0 : kRefused;
    }
    if (!request.json) std::cout << reply->message << "\n" << std::flush;
    std::optional<physical_state_t> claim;
    {
        std::unique_lock lock(mutex);
        arrived.wait_for(lock, request.within, [&] { return arrival.has_value(); });
        claim = arrival;
    }
    bus.unsubscribe(watch);
    const double took_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (!claim) {
        std::cerr << "diddy-ctl: " << request.robot << " did not arrive at " << reply->goal << " within "
                  << seconds_text(request.within) << "; diddy-ctl traffic says where it is and what it waits for\n";
        return kNoAnswer;
    }
    const bool known = claim->arrival == physical_state_t::ARRIVED;
    if (request.json) {
        std::cout << json_text({{"accepted", true}, {"message", reply->message}, {"robot", reply->robot},
                                {"goal", reply->goal}, {"route_m", reply->route_m}, {"arrived", known},
                                {"x", claim->x}, {"y", claim->y}, {"wall_s", took_s},
                                {"problem", claim->arrival_problem}})
                  << "\n";
    } else if (known) {
        char line[160];
        std::snprintf(line, sizeof line, "%s arrived at %s (%.2f, %.2f) after %.1f s", request.robot.c_str(),
                      reply->goal.c_str(), claim->x, claim->y, took_s);
        std::cout << line << "\n";
    } else {
        std::cerr << "diddy-ctl: " << request.robot << " stopped at " << reply->goal << " but " << claim->arrival_problem
                  << "\n";
    }
    return known ? 0 : kArrivalUnknown;
}

int show_traffic(runtime::Bus& bus, std::chrono::milliseconds timeout, bool json) {
    const auto wait = std::max(timeout, std::chrono::milliseconds(1500));  // it reports once a second
    const auto status = first<traffic_status_t>(bus, channel::traffic_status, wait, [](const traffic_status_t&) { return true; });
    if (!status) {
        std::cerr << "diddy-ctl: no traffic component reported on " << channel::traffic_status << " within "
                  << seconds_text(wait) << "; is one running (diddy-ctl list), on the same --lcm-url?\n";
        return kNoAnswer;
    }
    if (json) {
        std::cout << json_text(to_json(*status)) << "\n";
        return 0;
    }
    std::cout << status->traffic << " on " << status->lanes << ": up to " << status->deadlock_free_up_to
              << " robots cannot deadlock; " << status->moves << " moves, " << status->arrivals << " arrivals, "
              << status->deadlocks << " deadlocks" << (status->recovering ? " (recovering: granting nothing yet)" : "")
              << "\n";
    char line[256];
    std::snprintf(line, sizeof line, "%-10s %-8s %-16s %-16s %-8s %8s %8s  %s\n", "ROBOT", "STATE", "NODE", "GOAL",
                  "HELD-BY", "HELD-S", "LONGEST", "MESSAGE");
    std::cout << line;
    for (const auto& robot : status->robots) {
        std::snprintf(line, sizeof line, "%-10s %-8s %-16s %-16s %-8s %8.1f %8.1f  %s\n", robot.name.c_str(),
                      traffic_state_name(robot.state), robot.node.c_str(), robot.goal.empty() ? "-" : robot.goal.c_str(),
                      robot.held_by.empty() ? "-" : robot.held_by.c_str(), robot.held_s, robot.longest_hold_s,
                      robot.message.c_str());
        std::cout << line;
    }
    return 0;
}

}  // namespace diddy::ctl
