// dispatcher: transport tasks for the traffic component's fleet (docs/tasks.md). It takes tasks
// on DIDDY_TASK_REQUEST, stores every step of each in the whiteboard through diddy-dbwriter
// (DIDDY_TASK_EVENT, receipted by DIDDY_DB_COMMIT), and drives them by asking traffic for moves.
// It learns the lane graph and the robots from traffic's status, and the whiteboard's file from
// the writer's. Its state is the whiteboard: a reload or a restart reads the tasks back from it.
//
// Config: [dispatcher] in docs/configuration.md.

#include "dispatcher.hpp"
#include "dispatcher_config.hpp"
#include "lane_error.hpp"
#include "lane_file.hpp"
#include "recovered_tasks.hpp"
#include "whiteboard_reader.hpp"

#include <diddy/battery_t.hpp>
#include <diddy/channels.hpp>
#include <diddy/db_commit_t.hpp>
#include <diddy/dbwriter_status_t.hpp>
#include <diddy/dispatcher_status_t.hpp>
#include <diddy/log_throttle.hpp>
#include <diddy/physical_state_t.hpp>
#include <diddy/register_component.hpp>
#include <diddy/task_event_t.hpp>
#include <diddy/task_reply_t.hpp>
#include <diddy/task_request_t.hpp>
#include <diddy/traffic_reply_t.hpp>
#include <diddy/traffic_request_t.hpp>
#include <diddy/traffic_status_t.hpp>

#include <chrono>
#include <memory>
#include <set>

namespace {

using namespace diddy::dispatch;

// Events a dispatcher that stopped had on their way to the writer land within this: the
// whiteboard is read back only after it, and after a writer status sent later.
constexpr int64_t kSettleUs = 1'000'000;
// The writer reports once a second: not heard for this long after a start, it is missing.
constexpr int64_t kProblemAfterUs = 3'000'000;

int64_t wall_utime() {
    return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch())
        .count();
}

FleetRobot::State fleet_state(int8_t state) {
    switch (state) {
        case diddy::traffic_robot_t::IDLE: return FleetRobot::State::idle;
        case diddy::traffic_robot_t::MOVING: return FleetRobot::State::moving;
        case diddy::traffic_robot_t::HELD: return FleetRobot::State::held;
        case diddy::traffic_robot_t::FAILED: return FleetRobot::State::failed;
        default: return FleetRobot::State::unknown;
    }
}

class DispatcherComponent final : public diddy::Component {
public:
    explicit DispatcherComponent(diddy::Context& context)
        : Component(context), settings_(dispatcher_settings_from_config(config())), dispatcher_(settings_) {}

    diddy::Result on_start() override {
        started_wall_ = wall_utime();
        waiting_ = why_not_ready();
        context().subscribe<diddy::dbwriter_status_t>(
            diddy::channel::dbwriter_status, [this](const diddy::dbwriter_status_t& status) {
                writer_heard(status.database, status.whiteboard_id, status.last_task_event_id);
            });
        context().subscribe<diddy::db_commit_t>(diddy::channel::db_commit, [this](const diddy::db_commit_t& commit) {
            writer_heard(commit.database, commit.whiteboard_id, commit.last_task_event_id);
        });
        context().subscribe<diddy::traffic_status_t>(diddy::channel::traffic_status,
                                                     [this](const diddy::traffic_status_t& status) { traffic(status); });
        context().subscribe<diddy::traffic_reply_t>(diddy::channel::traffic_reply,
                                                    [this](const diddy::traffic_reply_t& reply) {
                                                        if (!ours_.count(reply.request_id)) return;
                                                        if (reply.accepted) {
                                                            dispatcher_.move_accepted(reply.robot, reply.request_id);
                                                        } else {
                                                            dispatcher_.move_refused(reply.robot, reply.request_id,
                                                                                     reply.message, now());
                                                        }
                                                        flush();
                                                    });
        context().subscribe<diddy::task_request_t>(diddy::channel::task_request,
                                                   [this](const diddy::task_request_t& request) { take(request); });
        context().every(std::chrono::microseconds(settings_.tick_us), [this] {
            dispatcher_.tick(now());
            flush();
        });
        context().every_wall_clock(std::chrono::milliseconds(200), [this] { recover_when_settled(); });
        context().every(std::chrono::seconds(1), [this] { publish_status(); });
        return diddy::Result::success("reading its tasks back from the whiteboard once diddy-dbwriter reports");
    }

private:
    int64_t now() { return context().clock().now_utime(); }

    void writer_heard(const std::string& database, const std::string& whiteboard_id, int64_t last_task_event_id) {
        if (whiteboard_.empty()) {
            whiteboard_ = database;
            whiteboard_id_ = whiteboard_id;
        } else if (whiteboard_id != whiteboard_id_) {
            // A second writer of another file on this bus: its receipts say nothing of ours. It
            // commits up to a thousand times a second: said once, then every 1000th.
            if (diddy::worth_logging(++other_writer_heard_)) {
                log().warn("a writer of another whiteboard ({}) is on the bus; tasks stay in {} ({} times so far)",
                           database, whiteboard_, other_writer_heard_);
            }
            return;
        }
        if (wall_utime() - started_wall_ >= kSettleUs) writer_since_settle_ = true;
        dispatcher_.stored(last_task_event_id);
        flush();
    }

    // What it waits for, with the fix; "" once nothing (the whiteboard is then read).
    std::string why_not_ready() const {
        if (!lanes_problem_.empty()) return lanes_problem_;
        if (!dispatcher_.has_lanes()) {
            return "waiting for the traffic component's status on " + std::string(diddy::channel::traffic_status) +
                   ": the dispatcher drives traffic's robots on traffic's lanes; load traffic with lanes and robots "
                   "(docs/traffic.md)";
        }
        if (whiteboard_.empty()) {
            return "waiting for diddy-dbwriter's status on " + std::string(diddy::channel::dbwriter_status) +
                   ": every task is stored in the whiteboard; start diddy-dbwriter on this bus (docs/tasks.md)";
        }
        if (!writer_since_settle_) return "about to read its tasks back from " + whiteboard_;
        return "";
    }

    // What `diddy-ctl list` shows: not the moments of a start, but what keeps it from working.
    std::string problem() const {
        if (dispatcher_.ready()) return "";
        if (!lanes_problem_.empty() || !reader_problem_.empty()) return waiting_;
        const bool long_after_start = wall_utime() - started_wall_ > kProblemAfterUs;
        return dispatcher_.has_lanes() && whiteboard_.empty() && long_after_start ? waiting_ : "";
    }

    void recover_when_settled() {
        if (dispatcher_.ready()) return;
        if (!reader_problem_.empty()) {
            waiting_ = reader_problem_;
        } else if (waiting_ = why_not_ready(); !waiting_.empty()) {
            return;
        }
        try {
            std::vector<std::string> skipped;
            RecoveredTasks stored = read_tasks(whiteboard_, &skipped);
            for (const std::string& task : skipped) log().warn("{} left out: a state this dispatcher does not know", task);
            dispatcher_.recover(stored, wall_utime(), now());
            log().info("{} open tasks read back from {} ({} submitted, {} delivered, {} cancelled over its life)",
                       stored.open.size(), whiteboard_, stored.counts.submitted, stored.counts.delivered,
                       stored.counts.cancelled);
            waiting_.clear();
            flush();
            publish_status();
            reader_problem_.clear();
        } catch (const diddy::whiteboard::WhiteboardError& error) {
            if (reader_problem_ != error.what()) log().warn("{}", error.what());  // once, not five times a second
            reader_problem_ = waiting_ = error.what();
        }
    }

    void traffic(const diddy::traffic_status_t& status) {
        if (!dispatcher_.has_lanes() && lanes_file_ != status.lanes) {
            try {
                auto lanes = std::make_shared<diddy::traffic::LaneGraph>(diddy::traffic::load_lanes(status.lanes).graph);
                dispatcher_.use_lanes(std::move(lanes));
                lanes_problem_.clear();
                log().info("lanes {} from traffic {}", status.lanes, status.traffic);
            } catch (const diddy::traffic::LaneError& error) {
                lanes_file_ = status.lanes;  // once, not every second
                lanes_problem_ = "traffic's lanes \"" + status.lanes + "\" cannot be read here: " + error.what() +
                                 " (run the dispatcher's host in the same directory as traffic's)";
                log().error("{}", lanes_problem_);
                return;
            }
        }
        std::vector<FleetRobot> robots;
        for (const auto& robot : status.robots) {
            robots.push_back({robot.name, fleet_state(robot.state), robot.node, robot.held_s});
            if (heard_.insert(robot.name).second) watch(robot.name);
        }
        dispatcher_.fleet(robots, now());
        flush();
    }

    // Its arrivals, and its battery.
    void watch(const std::string& robot) {
        context().subscribe<diddy::battery_t>(diddy::channel::for_robot(diddy::channel::battery, robot),
                                              [this, robot](const diddy::battery_t& battery) {
                                                  dispatcher_.battery(robot, battery.volts, now());
                                              });
        context().subscribe<diddy::physical_state_t>(
            diddy::channel::for_robot(diddy::channel::physical_state, robot),
            [this, robot](const diddy::physical_state_t& state) {
                if (state.arrival == diddy::physical_state_t::ARRIVAL_NONE) return;
                dispatcher_.arrival(robot, state.arrival_request_id, state.arrival == diddy::physical_state_t::ARRIVED,
                                    state.arrival_problem, now());
            });
    }

    void take(const diddy::task_request_t& request) {
        if (!dispatcher_.ready()) {
            return reply({request.request_id, false, 0,
                          "refused: dispatcher " + context().name() + " is not ready: " + waiting_});
        }
        if (request.action == diddy::task_request_t::ADD) {
            dispatcher_.add(request.request_id, request.pickup, request.dropoff, request.deadline_s, now());
        } else if (request.action == diddy::task_request_t::CANCEL) {
            dispatcher_.cancel(request.request_id, request.task_id, now());
        } else {
            return reply({request.request_id, false, 0,
                          "refused: action " + std::to_string(request.action) + " is neither ADD (1) nor CANCEL (2)"});
        }
        flush();
    }

    void reply(const TaskAnswer& answer) {
        diddy::task_reply_t reply{};
        reply.utime = now();
        reply.request_id = answer.request_id;
        reply.dispatcher = context().name();
        reply.accepted = answer.accepted;
        reply.task_id = answer.task_id;
        reply.message = answer.message;
        context().publish(diddy::channel::task_reply, reply);
        if (!answer.accepted) log().warn("request {}: {}", answer.request_id, answer.message);
    }

    void flush() {
        Outbox out = dispatcher_.take_outbox();
        const bool sim = context().clock().simulated();
        for (const TaskEvent& event : out.events) {
            diddy::task_event_t message{};
            message.utime = event.utime;
            message.sim_time = sim;
            message.dispatcher = context().name();
            message.event_id = event.event_id;
            message.previous_event_id = event.previous_event_id;
            message.task_id = event.task_id;
            message.event = event.event;
            message.state = event.state;
            message.robot = event.robot;
            message.detail = event.detail;
            message.held_s = event.held_s;
            message.request_id = event.request_id;
            message.pickup = event.pickup;
            message.dropoff = event.dropoff;
            message.deadline_utime = event.deadline_utime;
            context().publish(diddy::channel::task_event, message);
        }
        for (const MoveOrder& move : out.moves) {
            diddy::traffic_request_t message{};
            message.utime = now();
            message.request_id = move.move_id;
            message.robot = move.robot;
            message.action = move.cancel ? diddy::traffic_request_t::CANCEL : diddy::traffic_request_t::MOVE;
            message.place = move.place;
            // Traffic does not send the robot out of another's way while it loads or unloads.
            message.stay_ms = static_cast<int32_t>(move.stay_ms);
            if (ours_.size() > 4096) ours_.erase(ours_.begin());
            ours_.insert(move.move_id);
            context().publish(diddy::channel::traffic_request, message);
        }
        for (const TaskAnswer& answer : out.answers) reply(answer);
        for (const std::string& line : out.log) log().info("{}", line);
        if (!out.log.empty()) publish_status();
    }

    void publish_status() {
        diddy::dispatcher_status_t status{};
        status.utime = now();
        status.dispatcher = context().name();
        status.ready = dispatcher_.ready();
        status.message = waiting_;
        status.whiteboard = whiteboard_;
        status.stored_event_id = dispatcher_.stored_event_id();
        status.unstored_events = dispatcher_.unstored_events();
        const TaskCounts& counts = dispatcher_.counts();
        status.submitted = counts.submitted;
        status.delivered = counts.delivered;
        status.late = counts.late;
        status.cancelled = counts.cancelled;
        const int64_t at = now();
        for (const Task& task : dispatcher_.tasks()) {
            diddy::task_t row{};
            row.id = task.id;
            row.state = std::string(state_name(task.state));
            row.robot = task.robot;
            row.pickup = task.pickup;
            row.dropoff = task.dropoff;
            row.submitted_utime = task.submitted_utime;
            row.deadline_utime = task.deadline_utime;
            row.updated_utime = task.updated_utime;
            row.held_s = task.held_s;
            row.late = task.late_at(is_finished(task.state) ? task.updated_utime : at);
            row.detail = task.detail;
            status.tasks.push_back(std::move(row));
        }
        status.n_tasks = static_cast<int32_t>(status.tasks.size());
        for (const RobotView& robot : dispatcher_.robots()) {
            diddy::dispatcher_robot_t row{};
            row.name = robot.name;
            row.volts = robot.volts.value_or(-1.0);
            row.charging = robot.charging;
            row.charger = robot.charger;
            row.tasks = robot.tasks;
            row.detail = robot.detail;
            status.robots.push_back(std::move(row));
        }
        status.n_robots = static_cast<int32_t>(status.robots.size());
        context().publish(diddy::channel::dispatcher_status, status);
        // Without traffic it has nothing to dispatch, and says so only when asked: a single robot's
        // host loads it with every other component.
        if (!dispatcher_.ready() && reader_problem_.empty()) waiting_ = why_not_ready();
        context().report_problem(problem());
    }

    DispatcherSettings settings_;
    Dispatcher dispatcher_;
    int64_t started_wall_ = 0;
    bool writer_since_settle_ = false;
    std::string whiteboard_;
    std::string whiteboard_id_;
    uint64_t other_writer_heard_ = 0;  // commits and statuses of another whiteboard's writer
    std::string waiting_;
    std::string lanes_file_;     // the lanes it could not read: not tried again
    std::string lanes_problem_;
    std::string reader_problem_;
    std::set<std::string> heard_;
    std::set<int64_t> ours_;  // the ids of the moves and cancels it asked traffic for
};

}  // namespace

DIDDY_REGISTER_COMPONENT(DispatcherComponent, "dispatcher", "1.0.0")
