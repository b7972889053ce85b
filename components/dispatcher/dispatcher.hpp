#pragma once
// The dispatcher's logic, free of the bus (docs/tasks.md): it takes transport tasks, assigns each
// to a robot of the traffic component's fleet, and steps it through pickup and delivery by asking
// traffic for moves.
//
// - Write-ahead: every step of a task is an event, and nothing the robot does follows from it (a
//   move, the end of a dwell) before the whiteboard's writer says that event is stored
//   (stored()). The events form one chain, which the writer stores in order: a receipt for one
//   is a receipt for every event before it. A dispatcher started again reads
//   its tasks back (recover()) and goes on from the last stored step: it never loses a task it
//   answered for, and never runs a step twice. An accepted add or cancel is answered only then.
// - Cost: a task goes to the robot that would deliver it first, by the lane graph's distances at
//   speed_mps, behind what is already in its queue (at most queue_depth tasks each).
// - A robot that fails (traffic says FAILED) gives back the tasks it has not loaded; one it
//   carries is stranded until the robot answers again.
// - The battery (dispatcher_charging.cpp): a robot below low_battery_volts drives to the nearest
//   free charger before its next task and stays until charged_volts; the cost of a task counts
//   that time. Charging is no step of a task: a restarted dispatcher decides it again from the
//   battery and where the robot stands.
// - It decides nothing from the wall clock: every call takes the time.

#include "dispatcher_settings.hpp"
#include "lane_graph.hpp"
#include "task.hpp"

#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace diddy::dispatch {

// One robot as the traffic component reports it (traffic_robot_t).
struct FleetRobot {
    enum class State { unknown, idle, moving, held, failed };
    std::string name;
    State state = State::unknown;
    std::string node;    // the lane node it stands at or last passed
    double held_s = 0.0; // HELD: for how long, so far
};

// What the dispatcher asks the bus to carry.
struct TaskEvent {  // task_event_t
    int64_t event_id = 0;
    int64_t previous_event_id = 0;  // the one sent before it: the writer stores that one first
    int64_t task_id = 0;
    int64_t utime = 0;
    std::string event;
    std::string state;
    std::string robot;
    std::string detail;
    double held_s = 0.0;
    int64_t request_id = 0;  // "submitted" only
    std::string pickup;
    std::string dropoff;
    int64_t deadline_utime = 0;
};
struct MoveOrder {  // traffic_request_t
    std::string robot;
    int64_t move_id = 0;  // the request's id: a MOVE's is the move's
    std::string place;
    bool cancel = false;
    int64_t stay_ms = 0;  // at the goal: a task's loading or unloading
};
struct TaskAnswer {  // task_reply_t
    int64_t request_id = 0;
    bool accepted = false;
    int64_t task_id = 0;
    std::string message;
};
struct Outbox {
    std::vector<TaskEvent> events;  // new ones, and those sent again
    std::vector<MoveOrder> moves;
    std::vector<TaskAnswer> answers;
    std::vector<std::string> log;   // one line per step, for the component's log
};

// A robot as the dispatcher sees it, for the status (dispatcher_robot_t).
struct RobotView {
    std::string name;
    std::optional<double> volts;  // its newest battery reading, none heard yet
    bool charging = false;        // on its way to a charger or at one
    std::string charger;
    int tasks = 0;                // in its queue
    std::string detail;
};

struct TaskCounts {
    int64_t submitted = 0;
    int64_t delivered = 0;
    int64_t late = 0;
    int64_t cancelled = 0;
};

// What the whiteboard holds, read back at a start.
struct RecoveredTasks {
    std::vector<Task> open;      // by id
    std::vector<Task> finished;  // the newest few, by id
    std::map<int64_t, int64_t> task_of_request;
    int64_t last_task_id = 0;
    int64_t last_event_id = 0;
    TaskCounts counts;
};

class Dispatcher {
public:
    explicit Dispatcher(DispatcherSettings settings);

    // The lane graph the fleet drives on (the traffic component names its file).
    void use_lanes(std::shared_ptr<const traffic::LaneGraph> lanes);
    bool has_lanes() const { return lanes_ != nullptr; }
    // Its tasks as the whiteboard has them. Event ids go on from the larger of the stored ones
    // and id_floor (the wall clock in µs at the start): an event still on its way from a
    // dispatcher that crashed can never share an id with a new one. After it, ready().
    void recover(const RecoveredTasks& stored, int64_t id_floor, int64_t now_utime);
    bool ready() const { return ready_; }

    // The fleet as traffic reports it: positions, holds, failures.
    void fleet(const std::vector<FleetRobot>& robots, int64_t now_utime);
    // A robot's pathfinder claims an arrival for the move with this id (certain: ARRIVED).
    void arrival(const std::string& robot, int64_t move_id, bool certain, const std::string& problem,
                 int64_t now_utime);
    // Traffic accepted one of its moves: from now on, a robot idle short of the move's place
    // has finished or dropped it. Until then the move is sent again, with its id, every retry_us.
    // The same for a CANCEL, whose answer is this or a refusal.
    void move_accepted(const std::string& robot, int64_t move_id);
    // Traffic refused one of its moves: it is tried again after retry_us.
    void move_refused(const std::string& robot, int64_t move_id, const std::string& message, int64_t now_utime);
    // A robot's battery reading (battery_t.volts).
    void battery(const std::string& robot, double volts, int64_t now_utime);
    // The whiteboard has committed every event up to this id (db_commit_t.last_task_event_id).
    void stored(int64_t last_event_id);

    void add(int64_t request_id, const std::string& pickup, const std::string& dropoff, double deadline_s,
             int64_t now_utime);
    void cancel(int64_t request_id, int64_t task_id, int64_t now_utime);

    // Assigns, steps every robot's current task, resends what is not stored yet.
    void tick(int64_t now_utime);
    Outbox take_outbox();

    // For the status: open tasks by id, then the newest finished ones.
    std::vector<Task> tasks() const;
    std::vector<RobotView> robots() const;
    const TaskCounts& counts() const { return counts_; }
    int64_t stored_event_id() const { return stored_; }
    int unstored_events() const { return static_cast<int>(unstored_.size()); }

private:
    // A move asked of traffic and asked again, the same id, until traffic accepts it
    // (resend_unaccepted()): a robot's leg, and its way to a charger.
    struct PendingMove {
        int64_t id = 0;         // as last asked of traffic (0: none)
        int64_t sent = -1;      // when it was last sent
        bool accepted = false;  // traffic said so: an idle robot is then done with it
        int64_t stay_us = 0;    // how long the robot will stand at the goal (loading, unloading)
        bool cancel = false;    // a CANCEL of the robot's move, not a move
    };
    struct Robot {
        std::string name;
        FleetRobot::State state = FleetRobot::State::unknown;
        std::string node;
        std::deque<int64_t> queue;    // task ids, the current one first
        PendingMove leg_move;         // the move of the current leg
        PendingMove cancel_move;      // a CANCEL of a cancelled task's leg, until traffic answers it
        int64_t leg = 0;              // the event that began the leg the moves are for
        int64_t retry_at = 0;         // no move is sent before then (traffic refused the last)
        int refusals = 0;             // moves traffic refused in a row, since the last arrival
        int64_t idle_since = -1;      // idle, short of the leg's station, since
        int64_t arrived_move = 0;     // the newest move it claims to have arrived for
        bool arrived_certain = true;
        std::string arrival_problem;
        double hold_now_s = 0.0;      // the hold it is in
        double held_s = 0.0;          // holds since the current task's last event
        std::optional<double> volts;  // the battery, as last heard
        bool charging = false;        // low: to a charger or at one, until charged_volts
        std::string charger;          // the charger it goes to or stands at ("" none yet)
        PendingMove charge_move;      // the move to it
        std::string charge_detail;    // why it does not charge yet, or how far it is
        double charge_check_volts = 0.0;  // at the charger: the battery when last checked for a rise
        int64_t charge_check_at = -1;
        bool not_charging = false;        // no rise at the last check
        bool charge_decided = false;      // charge() has run for it since this dispatcher started
    };

    Robot& robot_named(const std::string& name);
    Robot* find_robot(const std::string& name);
    Task* find_task(int64_t id);
    bool settled(const Task& task) const { return task.last_event_id <= stored_; }
    bool available(const Robot& robot) const;
    std::optional<double> travel_s(const std::string& from, const std::string& to) const;
    // Until its queue is done, from robot.node (in *at: where it is then). *charge_first: it
    // charges before the first task it has not begun; false once that is counted.
    double busy_until(const Robot& robot, int64_t now, std::string* at, bool* charge_first) const;
    std::optional<double> delivery_s(const Robot& robot, const Task& task, int64_t now) const;
    std::optional<std::string> station_problem(const std::string& name, const char* role) const;
    void emit(Task& task, const std::string& event, TaskState state, const std::string& detail, int64_t now,
              std::optional<TaskAnswer> answer_when_stored = std::nullopt);
    void assign(int64_t now);
    void step(Robot& robot, int64_t now);
    void drive(Robot& robot, Task& task, const std::string& place, int64_t stay_us, int64_t now);
    // A new move with this id to `place`, sent now.
    void send_move(Robot& robot, PendingMove& move, int64_t id, const std::string& place, int64_t now,
                   int64_t stay_us = 0);
    // Sent and not accepted yet: true, and sent again once retry_us has passed since it last was.
    // A CANCEL too (robot.cancel_move, until traffic answers it); a new move replaces a CANCEL:
    // traffic drops the old route for the new one, and a late copy must not stop the new move.
    bool resend_unaccepted(const Robot& robot, PendingMove& move, const std::string& place, int64_t now);
    // On a leg to `station`: the move until its arrival, then the dwell there.
    void drive_or_stand(Robot& robot, Task& task, const std::string& station, TaskState dwell, int64_t dwell_us,
                        int64_t now);
    void fail(Robot& robot, int64_t now);
    // Charging (dispatcher_charging.cpp). needs_charge: it charges before its next task. charge():
    // one step towards a full battery; false once charged, and the robot goes on with its tasks.
    bool needs_charge(const Robot& robot) const;
    bool charge(Robot& robot, int64_t now);
    // The charger it would use from `from`: its own, else the nearest free one ("" none free).
    std::string charger_for(const Robot& robot, const std::string& from) const;
    // The time from `*at` to charged at a charger, and the charger in *at.
    double charge_s(const Robot& robot, std::string* at) const;
    void answer(TaskAnswer answer);
    void finish(Task& task);

    DispatcherSettings settings_;
    std::shared_ptr<const traffic::LaneGraph> lanes_;
    mutable std::map<std::pair<int, int>, double> route_m_;  // between stations, by the lanes
    bool ready_ = false;
    std::map<int64_t, Task> open_;        // by id
    std::deque<Task> finished_;           // the newest few
    std::map<std::string, Robot> robots_;
    std::map<int64_t, int64_t> task_of_request_;
    std::map<int64_t, TaskAnswer> answered_;  // request id -> answer, the last few
    std::map<int64_t, TaskEvent> unstored_;   // by event id
    std::map<int64_t, TaskAnswer> answer_when_stored_;  // by event id
    int64_t next_event_id_ = 1;
    int64_t last_event_sent_ = 0;  // the chain's end: stored, or sent after one that is
    int64_t last_task_id_ = 0;
    int64_t stored_ = 0;
    int64_t last_resend_ = 0;
    TaskCounts counts_;
    Outbox outbox_;
};

}  // namespace diddy::dispatch
