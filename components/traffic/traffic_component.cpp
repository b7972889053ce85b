// traffic: coordinates a fleet's routes on a lane graph (docs/traffic.md). It hears each robot's
// estimate (DIDDY_PHYSICAL_STATE/NAME) and the moves asked of it (DIDDY_TRAFFIC_REQUEST), and
// grants each robot the lane nodes ahead of it (DIDDY_TRAFFIC/NAME): every tick_ms of the host's
// clock when a grant changes, and all of them again every second. Its state (routes, grants,
// answered moves) crosses a reload, and a crash when isolated.
//
// Config: [traffic] in docs/configuration.md.

#include "fleet_traffic.hpp"
#include "lane_error.hpp"
#include "lane_file.hpp"
#include "traffic_config.hpp"

#include <diddy/channels.hpp>
#include <diddy/physical_state_t.hpp>
#include <diddy/register_component.hpp>
#include <diddy/traffic_grant_t.hpp>
#include <diddy/traffic_reply_t.hpp>
#include <diddy/traffic_request_t.hpp>
#include <diddy/traffic_status_t.hpp>

#include <chrono>

namespace {

using namespace diddy::traffic;

LoadedLanes lanes_from(const diddy::Config& config, const TrafficSettings& settings) {
    if (settings.lanes.empty()) return {};  // no fleet: it idles
    try {
        return load_lanes(settings.lanes);
    } catch (const LaneError& error) {
        throw diddy::ConfigError("config [" + config.section() + "] lanes = \"" + settings.lanes + "\": " + error.what());
    }
}

int8_t state_code(RobotState state) {
    switch (state) {
        case RobotState::unknown: return diddy::traffic_robot_t::UNKNOWN;
        case RobotState::idle: return diddy::traffic_robot_t::IDLE;
        case RobotState::moving: return diddy::traffic_robot_t::MOVING;
        case RobotState::held: return diddy::traffic_robot_t::HELD;
        case RobotState::failed: return diddy::traffic_robot_t::FAILED;
    }
    return diddy::traffic_robot_t::UNKNOWN;
}

class Traffic final : public diddy::Component {
public:
    explicit Traffic(diddy::Context& context)
        : Component(context),
          settings_(traffic_settings_from_config(config())),
          lanes_(lanes_from(config(), settings_)),
          traffic_(lanes_.graph, settings_, context.clock().now_utime()) {}

    diddy::Result on_start() override {
        if (settings_.lanes.empty()) {
            // As `diddy-host --load build/components/*.so` loads it: it drives nothing, and says
            // so to whoever asks it for a move.
            context().subscribe<diddy::traffic_request_t>(
                diddy::channel::traffic_request, [this](const diddy::traffic_request_t& request) {
                    MoveAnswer idle;
                    idle.message = "refused: traffic " + context().name() +
                                   " drives no robot: give it lanes and robots in its config (docs/traffic.md)";
                    reply(request, idle);
                });
            return diddy::Result::success("no lanes and no robots configured: it drives no robot");
        }
        for (const std::string& robot : settings_.robots) {
            context().subscribe<diddy::physical_state_t>(
                diddy::channel::for_robot(diddy::channel::physical_state, robot),
                [this, robot](const diddy::physical_state_t& state) {
                    traffic_.observe(robot, state.x, state.y, state.has_destination, now());
                });
        }
        context().subscribe<diddy::traffic_request_t>(diddy::channel::traffic_request,
                                                      [this](const diddy::traffic_request_t& request) { answer(request); });
        traffic_.heard_all(now());  // started again after a stop: the silence was its own
        context().every(std::chrono::microseconds(settings_.tick_us), [this] { tick(); });
        context().every(std::chrono::seconds(1), [this] {
            for (const TrafficGrant& grant : traffic_.grants()) publish(grant);
            publish_status();
        });
        std::string robots;
        for (const std::string& robot : settings_.robots) robots += (robots.empty() ? "" : ", ") + robot;
        const std::string driving =
            fmt::format("{} robots ({}) on {}: {} nodes; up to {} robots cannot deadlock on it", settings_.robots.size(),
                        robots, settings_.lanes, lanes_.graph.size(), lanes_.deadlock_free_up_to);
        log().info("{}", driving);
        return diddy::Result::success(driving);
    }

    std::optional<std::string> save_state() override {
        if (settings_.lanes.empty()) return std::nullopt;
        return traffic_.save();
    }

    diddy::Result restore_state(const std::string& saved) override {
        if (auto why = traffic_.restore(saved, now())) {
            log().warn("saved state not taken: {}", *why);
            return diddy::Result::success();  // it starts afresh, and recovers as after a crash
        }
        return diddy::Result::success();
    }

private:
    int64_t now() { return context().clock().now_utime(); }

    void tick() {
        for (const TrafficGrant& grant : traffic_.tick(now())) publish(grant);
        const auto events = traffic_.take_events();
        for (const std::string& line : events) log().info("{}", line);
        if (!events.empty()) publish_status();
    }

    void answer(const diddy::traffic_request_t& request) {
        MoveAnswer answer;
        if (request.action == diddy::traffic_request_t::MOVE) {
            answer = traffic_.move(request.robot, request.place, request.x, request.y, request.request_id, now(),
                                   int64_t{request.stay_ms} * 1000);
        } else if (request.action == diddy::traffic_request_t::CANCEL) {
            answer = traffic_.cancel(request.robot, request.request_id, now());
        } else {
            answer.message = "refused: action " + std::to_string(request.action) + " is neither MOVE (1) nor CANCEL (2)";
        }
        if (!answer.accepted && request.request_id != last_refused_) {  // once, not for each resend
            last_refused_ = request.request_id;
            log().warn("request {} for {}: {}", request.request_id, request.robot, answer.message);
        }
        reply(request, answer);
        tick();  // grant the new route now, not at the next tick
    }

    void reply(const diddy::traffic_request_t& request, const MoveAnswer& answer) {
        diddy::traffic_reply_t reply{};
        reply.utime = now();
        reply.request_id = request.request_id;
        reply.traffic = context().name();
        reply.robot = request.robot;
        reply.accepted = answer.accepted;
        reply.message = answer.message;
        reply.goal = answer.goal;
        reply.route_m = answer.route_m;
        context().publish(diddy::channel::traffic_reply, reply);
    }

    void publish(const TrafficGrant& grant) {
        diddy::traffic_grant_t message{};
        message.utime = now();
        message.traffic = context().name();
        message.move_id = grant.move_id;
        message.grant_id = grant.grant_id;
        message.to_goal = grant.to_goal;
        message.n_points = static_cast<int32_t>(grant.points.size());
        for (const auto& [x, y] : grant.points) message.points.push_back({x, y});
        context().publish(diddy::channel::for_robot(diddy::channel::traffic, grant.robot), message);
    }

    void publish_status() {
        diddy::traffic_status_t status{};
        status.utime = now();
        status.traffic = context().name();
        status.lanes = settings_.lanes;
        status.deadlock_free_up_to = lanes_.deadlock_free_up_to;
        status.recovering = traffic_.recovering(now());
        status.moves = traffic_.moves();
        status.arrivals = traffic_.arrivals();
        status.deadlocks = traffic_.deadlocks();
        std::string problem;
        for (const RobotView& view : traffic_.robots(now())) {
            diddy::traffic_robot_t robot{};
            robot.name = view.name;
            robot.state = state_code(view.state);
            robot.node = view.node;
            robot.goal = view.goal;
            robot.move_id = view.move_id;
            robot.held_by = view.held_by;
            robot.held_s = view.held_s;
            robot.longest_hold_s = view.longest_hold_s;
            robot.message = view.message;
            status.robots.push_back(std::move(robot));
            if (view.state == RobotState::failed) problem += (problem.empty() ? "" : "; ") + view.name + " " + view.message;
        }
        status.n_robots = static_cast<int32_t>(status.robots.size());
        context().publish(diddy::channel::traffic_status, status);
        context().report_problem(problem);
    }

    TrafficSettings settings_;
    LoadedLanes lanes_;
    FleetTraffic traffic_;
    int64_t last_refused_ = 0;
};

}  // namespace

DIDDY_REGISTER_COMPONENT(Traffic, "traffic", "1.0.0")
