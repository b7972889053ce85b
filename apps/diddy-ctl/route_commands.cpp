#include "route_commands.hpp"

#include "exit_codes.hpp"
#include "output.hpp"
#include "program_name.hpp"
#include "route_session.hpp"
#include "route_watch.hpp"

#include <diddy/channels.hpp>
#include <diddy/command_t.hpp>
#include <diddy/physical_state_t.hpp>
#include <diddy/robot_name.hpp>

#include <nlohmann/json.hpp>

#include <cmath>
#include <set>
#include <cstdio>
#include <future>
#include <iostream>
#include <string>

namespace diddy::ctl {

namespace {

// How far (per axis, m) the simulator's true robot may be from the pathfinder's estimate for
// its claimed arrival to stand: what a noisy run's estimate is off (sim_noise's: 0.16 m) and
// more. Against the estimate, not the destination: a pathfinder with a wider
// destination_margin_m stops farther away, and that is no wrong estimate.
constexpr double kEstimateAgreesM = 0.25;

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

// 120, 0.5, 90.25: as a user writes the limit.
std::string seconds_text(double seconds) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", seconds);
    return text;
}

bool estimate_agrees(const physical_state_t& estimate, double true_x, double true_y) {
    return std::abs(true_x - estimate.x) <= kEstimateAgreesM && std::abs(true_y - estimate.y) <= kEstimateAgreesM;
}

// The pathfinder's claim for this goal decides: the estimate alone never says "arrived" (a
// pathfinder installed anew believes it stands at its start). With a simulator the true pose
// must agree too.
// `cut_short`: the route was not over but its robot time was: not arrived, for that reason;
// the report is of the state at the limit.
int report_arrival(const RouteSession::Arrival& arrival, int64_t request_id, const RouteRequest& request,
                   double wall_s, const std::string& what, const nlohmann::json& answers,
                   const std::string& cut_short = "") {
    const auto& state = arrival.state;
    const bool claimed = state.arrival_request_id == request_id && state.arrival != physical_state_t::ARRIVAL_NONE;
    const bool known = claimed && state.arrival == physical_state_t::ARRIVED;
    const bool truth_agrees = !arrival.truth || estimate_agrees(state, arrival.truth->x, arrival.truth->y);
    std::string why;  // why it did not arrive, with the fix
    int code = 0;
    if (!cut_short.empty()) {
        code = kNoAnswer;
        why = cut_short;
    } else if (!claimed) {
        code = kRefused;
        why = "the route ended at " + where_text(state.x, state.y, state.bearing_deg, request) +
              " without the pathfinder reaching " + what +
              ": was the route replaced (another goto, a cancel), a waypoint refused, or the pathfinder started "
              "anew? its log says why";
    } else if (!known) {
        code = kArrivalUnknown;
        why = "the pathfinder stopped where it believes " + what + " is, but cannot know it arrived: " +
              (state.arrival_problem.empty() ? std::string("(it gave no reason)") : state.arrival_problem);
    } else if (!truth_agrees) {
        code = kNotThere;
        const auto& truth = *arrival.truth;
        char distance[96];
        std::snprintf(distance, sizeof distance, "%.3f m away, %.3f m from the estimate",
                      std::hypot(truth.x - request.x, truth.y - request.y), std::hypot(truth.x - state.x, truth.y - state.y));
        why = "the pathfinder says it arrived at " + what + ", but the true robot (DIDDY_GROUND_TRUTH) is " +
              distance + ": its estimate is wrong. A pathfinder installed anew starts at its start_x, "
              "start_y (a reload keeps the estimate, an uninstall does not): put the robot there or set them";
    }
    const double robot_s = arrival.first ? (state.utime - arrival.first->utime) / 1e6 : 0.0;
    if (request.json) {
        nlohmann::json out = {{"arrived", code == 0},
                              {"destination", {request.x, request.y}},
                              {"robot_time_s", robot_s},
                              {"wall_time_s", wall_s},
                              {"margin", "per axis: the pathfinder's destination_margin_m in x and in y"},
                              {"estimate", offsets_json(state.x, state.y, state.bearing_deg, request)},
                              {"estimate_distance_m", std::hypot(state.x - request.x, state.y - request.y)},
                              {"answers", answers}};
        if (code != 0) {
            out["exit_code"] = code;
            out["reason"] = why;
        }
        if (arrival.truth) {
            const auto& truth = *arrival.truth;
            out["truth"] = offsets_json(truth.x, truth.y, truth.bearing_deg, request);
            out["truth_distance_m"] = std::hypot(truth.x - request.x, truth.y - request.y);
        }
        std::cout << json_text(out) << "\n";
        return code;
    }
    if (code == kRefused) {
        std::cerr << program_name() << ": " << why << "\n";
        return code;
    }
    if (code == 0) {
        std::printf("arrived at %s in %.2f s of robot time (%.3f s wall)\n", what.c_str(), robot_s, wall_s);
    } else {
        std::fflush(stdout);
        std::cerr << program_name() << ": " << why << "\n";
    }
    std::printf("  estimate: %s\n", where_text(state.x, state.y, state.bearing_deg, request).c_str());
    if (arrival.truth) {
        const auto& truth = *arrival.truth;
        std::printf("  true:     %s\n", where_text(truth.x, truth.y, truth.bearing_deg, request).c_str());
    } else {
        std::printf("  true:     unknown (nothing on DIDDY_GROUND_TRUTH: no simulator)\n");
    }
    if (code == 0) {
        std::printf("  (arrived: the pathfinder says so, its estimate within its destination_margin_m in x and in y)\n");
    }
    return code;
}

// What to try when no pathfinder answered: the robots the hosts name, when the command went to
// another (a fleet's robots all have names; `--robot` says which).
std::string which_robot_hint(const host_client::BusDirectory& directory, const std::string& robot) {
    std::set<std::string> robots;
    for (const auto& [name, host] : directory.hosts) {
        for (const auto& component : host.components) {
            if (!component.robot.empty()) robots.insert(component.robot);
        }
    }
    std::string listed;
    for (const auto& name : robots) listed += (listed.empty() ? "" : ", ") + name;
    if (!robots.empty() && robots.count(robot) == 0) {
        return (robot.empty() ? "the robots on the bus are " + listed + ": say which with --robot NAME; "
                              : "no component serves robot " + robot + "; the robots on the bus are " + listed + "; ");
    }
    return "is one running (diddy-ctl list)? ";
}

int say_why(const RouteRequest& request, int code, const std::string& why, const nlohmann::json& answers) {
    if (request.json) {
        std::cout << json_text({{"arrived", false}, {"exit_code", code}, {"reason", why}, {"answers", answers}}) << "\n";
    } else {
        std::cerr << program_name() << ": " << why << "\n";
    }
    return code;
}

}  // namespace

int run_route_command(runtime::Bus& bus, host_client::HostClient& client, const RouteRequest& request) {
    if (!request.cancel && (!std::isfinite(request.x) || !std::isfinite(request.y))) {
        std::cerr << "diddy-ctl: goto " << request.x << " " << request.y << ": give finite coordinates in metres\n";
        return 2;
    }
    const int8_t action = request.cancel ? command_t::CANCEL : request.append ? command_t::APPEND : command_t::GOTO;
    const std::string what = request.cancel ? "cancel"
                                            : std::string(request.append ? "waypoint " : "destination ") +
                                                  point_text(request.x, request.y);
    RouteSession session(bus, request.robot, action, request.x, request.y);
    // Who drives the route, from the hosts' own statuses, asked while the pathfinders answer:
    // the pathfinders that take it, and the robot components that turn its states into
    // engine power. Asked before the command goes out, so that what happens to them after
    // their answer (a stop, a host killed) is watched.
    std::future<host_client::BusDirectory> discovery;
    if (request.answer && !request.cancel) {
        discovery = std::async(std::launch::async, [&client, &request] {
            return client.discover("", request.answer_timeout, request.gather);
        });
    }
    auto sent_at = std::chrono::steady_clock::now();
    session.send();
    if (!request.answer) {
        std::cout << "sent " << what << " (not waiting for an answer)\n";
        return 0;
    }
    const auto answers = session.answers(request.answer_timeout, request.gather);
    if (answers.empty()) {
        std::cerr << program_name() << ": no pathfinder answered " << what << " on "
                  << channel::for_robot(channel::command_reply, request.robot) << " within "
                  << std::chrono::duration<double>(request.answer_timeout).count() << " s on " << bus.url() << "; "
                  << which_robot_hint(client.discover("", request.answer_timeout, request.gather), request.robot)
                  << "--no-wait sends without waiting\n";
        return kNoAnswer;
    }
    bool refused = false;
    nlohmann::json answered = nlohmann::json::array();
    for (const auto& answer : answers) {
        refused = refused || !answer.accepted;
        nlohmann::json route = nlohmann::json::array();  // a pathfinder with a map: its planned route
        for (const auto& point : answer.route) route.push_back({point.x, point.y});
        answered.push_back({{"pathfinder", answer.pathfinder}, {"accepted", answer.accepted != 0},
                            {"message", answer.message}, {"waypoints", answer.waypoints}, {"route", route}});
        if (!request.json && (request.print_when_taken || !answer.accepted)) {
            (answer.accepted ? std::cout : std::cerr)
                << (answer.accepted ? "" : program_name() + ": refused: ") << answer.pathfinder << ": " << answer.message << "\n";
        }
    }
    if (refused) {
        if (request.json) std::cout << json_text({{"answers", answered}}) << "\n";
        return kRefused;
    }
    if (request.cancel) {
        if (request.json) std::cout << json_text({{"answers", answered}}) << "\n";
        return 0;
    }
    if (request.once_taken) {
        if (const std::string why = request.once_taken(); !why.empty()) {
            return say_why(request, kNoAnswer, why, answered);
        }
        // The route begins only now (a batch run's simulator has just started): its wall time
        // counts from here, as its robot time counts from the first state after the answers.
        sent_at = std::chrono::steady_clock::now();
    }
    const host_client::BusDirectory directory = discovery.get();
    const std::string not_driven = directory.hosts.empty() ? "" : why_not_driven(directory, request.robot);
    if (!request.arrival) {
        if (!request.print_when_taken && not_driven.empty()) return 0;
        if (request.json) {
            nlohmann::json out = {{"answers", answered}};
            if (!not_driven.empty()) out["warning"] = not_driven;
            std::cout << json_text(out) << "\n";
        } else if (!not_driven.empty()) {
            std::cerr << program_name() << ": warning: " << not_driven << "\n";
        }
        return 0;
    }
    if (!not_driven.empty()) return say_why(request, kNotDriven, not_driven, answered);
    RouteDrivers watched;
    for (const auto& answer : answers) {
        if (!answer.accepted) continue;
        auto found = find_instances(directory, "", answer.pathfinder);
        if (found.empty()) found = find_instances(client.discover("", request.answer_timeout, request.gather), "",
                                                  answer.pathfinder);  // installed a moment ago?
        if (found.empty()) {
            return say_why(request, kPathfinderGone,
                           "the pathfinder '" + answer.pathfinder + "' took " + what +
                               ", but no host lists it now: it went away (or its host); diddy-ctl list shows what runs",
                           answered);
        }
        watched.pathfinders.insert(watched.pathfinders.end(), found.begin(), found.end());
    }
    for (auto& robot : find_instances(directory, "robot.so", "")) {
        if (robot.status.state == component_status_t::ACTIVE && robot.status.robot == request.robot) {
            watched.robots.push_back(robot);
        }
    }
    session.watch(watched.pathfinders);
    session.watch(watched.robots);
    if (request.within_robot) session.limit_robot_time(*request.within_robot);

    const auto deadline = std::chrono::steady_clock::now() + request.within;
    for (;;) {
        const RouteSession::Outcome outcome = session.wait(deadline);
        if (outcome.kind == RouteSession::Outcome::Kind::timed_out) {
            return say_why(request, kNoAnswer,
                           "the robot did not arrive at " + what + " within " +
                               seconds_text(std::chrono::duration<double>(request.within).count()) + " s",
                           answered);
        }
        const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - sent_at).count();
        if (outcome.kind == RouteSession::Outcome::Kind::robot_time_over) {
            return report_arrival(*outcome.arrival, session.request_id(), request, wall_s, what, answered,
                                  "the robot did not arrive at " + what + " within " +
                                      seconds_text(std::chrono::duration<double>(*request.within_robot).count()) +
                                      " s of robot time");
        }
        if (outcome.kind == RouteSession::Outcome::Kind::route_over) {
            return report_arrival(*outcome.arrival, session.request_id(), request, wall_s, what, answered);
        }
        const Verdict verdict = judge_host(client, outcome.host, watched, request.answer_timeout, what);
        if (verdict.exit_code != 0) return say_why(request, verdict.exit_code, verdict.why, answered);
        session.clear(outcome.host);
    }
}

}  // namespace diddy::ctl
