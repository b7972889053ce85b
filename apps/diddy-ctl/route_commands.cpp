#include "route_commands.hpp"

#include "exit_codes.hpp"
#include "output.hpp"
#include "route_session.hpp"

#include <diddy/command_t.hpp>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

namespace diddy::ctl {

namespace {

// After the first answer, how long the others' (several pathfinders) may take.
constexpr auto kGatherAnswers = std::chrono::milliseconds(100);
// How close (per axis, m) a robot whose route is over must be to the request to count as
// there: the pathfinder's margin (0.10 m by default) plus the braking distance after it.
constexpr double kArrivedWithinM = 0.25;

std::string point_text(double x, double y) {
    char text[64];
    std::snprintf(text, sizeof text, "(%.6f, %.6f)", x, y);
    return text;
}

// "(2.491, 3.469) bearing 26.7, off by dx -0.009, dy -0.031 (0.033 m)": the pathfinder's
// destination_margin_m holds per axis, so the offsets say what counted.
std::string where_text(double x, double y, double bearing, const RouteRequest& request) {
    char text[160];
    std::snprintf(text, sizeof text, "(%.3f, %.3f) bearing %.1f, off by dx %+.3f, dy %+.3f (%.3f m)", x, y, bearing,
                  x - request.x, y - request.y, std::hypot(x - request.x, y - request.y));
    return text;
}

nlohmann::json offsets_json(double x, double y, double bearing, const RouteRequest& request) {
    return {{"x", x}, {"y", y}, {"bearing_deg", bearing}, {"dx", x - request.x}, {"dy", y - request.y},
            {"distance_m", std::hypot(x - request.x, y - request.y)}};
}

int report_arrival(const RouteSession::Arrival& arrival, const RouteRequest& request, double wall_s,
                   const std::string& what, const nlohmann::json& answers) {
    const auto& state = arrival.state;
    if (std::abs(state.x - request.x) > kArrivedWithinM || std::abs(state.y - request.y) > kArrivedWithinM) {
        std::cerr << "diddy-ctl: the route ended at " << where_text(state.x, state.y, state.bearing_deg, request)
                  << ", not at " << what << ": was a waypoint refused? the pathfinder's log says why\n";
        return kRefused;
    }
    const double robot_s = arrival.first ? (state.utime - arrival.first->utime) / 1e6 : 0.0;
    if (request.json) {
        nlohmann::json out = {{"arrived", true},
                              {"destination", {request.x, request.y}},
                              {"robot_time_s", robot_s},
                              {"wall_time_s", wall_s},
                              {"margin", "per axis: the pathfinder's destination_margin_m in x and in y"},
                              {"estimate", offsets_json(state.x, state.y, state.bearing_deg, request)},
                              {"estimate_distance_m", std::hypot(state.x - request.x, state.y - request.y)},
                              {"answers", answers}};
        if (arrival.truth) {
            const auto& truth = *arrival.truth;
            out["truth"] = offsets_json(truth.x, truth.y, truth.bearing_deg, request);
            out["truth_distance_m"] = std::hypot(truth.x - request.x, truth.y - request.y);
        }
        std::cout << json_text(out) << "\n";
        return 0;
    }
    std::printf("arrived at %s in %.2f s of robot time (%.2f s wall)\n", what.c_str(), robot_s, wall_s);
    std::printf("  estimate: %s\n", where_text(state.x, state.y, state.bearing_deg, request).c_str());
    if (arrival.truth) {
        const auto& truth = *arrival.truth;
        std::printf("  true:     %s\n", where_text(truth.x, truth.y, truth.bearing_deg, request).c_str());
    } else {
        std::printf("  true:     unknown (nothing on DIDDY_GROUND_TRUTH: no simulator)\n");
    }
    std::printf("  (arrived: the estimate within the pathfinder's destination_margin_m in x and in y)\n");
    return 0;
}

}  // namespace

int run_route_command(runtime::Bus& bus, const RouteRequest& request) {
    if (!request.cancel && (!std::isfinite(request.x) || !std::isfinite(request.y))) {
        std::cerr << "diddy-ctl: goto " << request.x << " " << request.y << ": give finite coordinates in metres\n";
        return 2;
    }
    const int8_t action = request.cancel ? command_t::CANCEL : request.append ? command_t::APPEND : command_t::GOTO;
    const std::string what = request.cancel ? "cancel"
                                            : std::string(request.append ? "waypoint " : "destination ") +
                                                  point_text(request.x, request.y);
    RouteSession session(bus, action, request.x, request.y);
    const auto sent_at = std::chrono::steady_clock::now();
    session.send();
    if (!request.answer) {
        std::cout << "sent " << what << " (not waiting for an answer)\n";
        return 0;
    }
    const auto answers = session.answers(request.answer_timeout, kGatherAnswers);
    if (answers.empty()) {
        std::cerr << "diddy-ctl: no pathfinder answered " << what << " on DIDDY_COMMAND_REPLY within "
                  << std::chrono::duration<double>(request.answer_timeout).count() << " s on " << bus.url()
                  << "; is one running (diddy-ctl list)? --no-wait sends without waiting\n";
        return kNoAnswer;
    }
    bool refused = false;
    nlohmann::json answered = nlohmann::json::array();
    for (const auto& answer : answers) {
        refused = refused || !answer.accepted;
        answered.push_back({{"pathfinder", answer.pathfinder}, {"accepted", answer.accepted != 0},
                            {"message", answer.message}, {"waypoints", answer.waypoints}});
        if (!request.json) {
            (answer.accepted ? std::cout : std::cerr)
                << (answer.accepted ? "" : "diddy-ctl: refused: ") << answer.pathfinder << ": " << answer.message << "\n";
        }
    }
    if (request.json && (refused || !request.arrival)) {
        std::cout << json_text({{"answers", answered}}) << "\n";
    }
    if (refused) {
        return kRefused;
    }
    if (!request.arrival) {
        return 0;
    }
    const auto arrival = session.wait_until_route_over(request.within);
    if (!arrival) {
        std::cerr << "diddy-ctl: the robot did not arrive at " << what << " within "
                  << std::chrono::duration<double>(request.within).count() << " s\n";
        return kNoAnswer;
    }
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - sent_at).count();
    return report_arrival(*arrival, request, wall_s, what, answered);
}

}  // namespace diddy::ctl
