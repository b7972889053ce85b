#include "dispatcher.hpp"

#include "lane_routes.hpp"

#include <diddy/log_throttle.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <tuple>

namespace diddy::dispatch {

namespace {

constexpr std::size_t kFinishedKept = 20;
constexpr std::size_t kAnswersKept = 256;

double seconds(int64_t us) { return static_cast<double>(us) / 1e6; }

}  // namespace

Dispatcher::Dispatcher(DispatcherSettings settings) : settings_(settings) {}

void Dispatcher::use_lanes(std::shared_ptr<const traffic::LaneGraph> lanes) {
    lanes_ = std::move(lanes);
    route_m_.clear();
}

void Dispatcher::recover(const RecoveredTasks& stored, int64_t id_floor, int64_t now) {
    open_.clear();
    for (Task task : stored.open) {
        // A dwell the dispatcher was in when it stopped is stood again in full: the robot may have
        // been moved since, and a short second wait is cheaper than a load left behind.
        if (task.state == TaskState::loading) task.dwell_until = now + settings_.loading_us;
        if (task.state == TaskState::unloading) task.dwell_until = now + settings_.unloading_us;
        open_[task.id] = task;
    }
    finished_.assign(stored.finished.begin(), stored.finished.end());
    task_of_request_ = stored.task_of_request;
    last_task_id_ = stored.last_task_id;
    counts_ = stored.counts;
    stored_ = std::max(stored_, stored.last_event_id);
    next_event_id_ = std::max(stored.last_event_id, id_floor) + 1;
    last_event_sent_ = stored.last_event_id;  // stored: the new chain goes on from it
    // Each robot's queue as it was: the task it is on first, then those waiting behind it.
    auto order = [](const Task& task) {
        if (carries_load(task.state)) return 0;
        return task.state == TaskState::to_pickup ? 1 : 2;
    };
    std::vector<const Task*> queued;
    for (const auto& [id, task] : open_) {
        if (!task.robot.empty() && task.state != TaskState::queued) queued.push_back(&task);
    }
    std::stable_sort(queued.begin(), queued.end(),
                     [&](const Task* a, const Task* b) { return order(*a) < order(*b); });
    for (const Task* task : queued) robot_named(task->robot).queue.push_back(task->id);
    ready_ = true;
    // A robot traffic called failed before the tasks were read gives them back now.
    for (auto& [name, robot] : robots_) {
        if (robot.state == FleetRobot::State::failed) fail(robot, now);
    }
}

Dispatcher::Robot& Dispatcher::robot_named(const std::string& name) {
    Robot& robot = robots_[name];
    robot.name = name;
    return robot;
}

Dispatcher::Robot* Dispatcher::find_robot(const std::string& name) {
    const auto found = robots_.find(name);
    return found == robots_.end() ? nullptr : &found->second;
}

Task* Dispatcher::find_task(int64_t id) {
    const auto found = open_.find(id);
    return found == open_.end() ? nullptr : &found->second;
}

void Dispatcher::fleet(const std::vector<FleetRobot>& robots, int64_t now) {
    using State = FleetRobot::State;
    for (const FleetRobot& seen : robots) {
        Robot& robot = robot_named(seen.name);
        const State before = robot.state;
        robot.state = seen.state;
        robot.node = seen.node;
        // Holds are added up as they end: traffic reports the one going on, and a new one
        // starts from zero.
        if (seen.state == State::held && seen.held_s >= robot.hold_now_s) {
            robot.hold_now_s = seen.held_s;
        } else {
            robot.held_s += robot.hold_now_s;
            robot.hold_now_s = seen.state == State::held ? seen.held_s : 0.0;
        }
        if (seen.state != State::idle) {
            robot.idle_since = -1;
        } else if (robot.idle_since < 0) {
            robot.idle_since = now;
        }
        if (seen.state == State::failed && before != State::failed) fail(robot, now);
    }
}

void Dispatcher::arrival(const std::string& name, int64_t move_id, bool certain, const std::string& problem,
                         int64_t) {
    Robot* robot = find_robot(name);
    if (robot == nullptr || move_id == 0) return;
    robot->arrived_move = move_id;
    robot->arrived_certain = certain;
    robot->arrival_problem = problem;
}

void Dispatcher::move_accepted(const std::string& name, int64_t move_id) {
    Robot* robot = find_robot(name);
    if (robot == nullptr || move_id == 0) return;
    if (robot->cancel_move.id == move_id) {
        robot->cancel_move = {};
        return;
    }
    for (PendingMove* move : {&robot->leg_move, &robot->charge_move}) {
        if (move->id != move_id || move->accepted) continue;
        move->accepted = true;
        robot->idle_since = -1;  // a report of it idle from before traffic had the move is stale
        return;
    }
}

void Dispatcher::move_refused(const std::string& name, int64_t move_id, const std::string& message, int64_t now) {
    Robot* robot = find_robot(name);
    if (robot != nullptr && move_id != 0 && robot->cancel_move.id == move_id) {
        // Traffic refuses a CANCEL only for a robot it does not know: nothing to stop there.
        outbox_.log.push_back(fmt::format("{}: traffic refused cancel {}: {}", name, move_id, message));
        robot->cancel_move = {};
        return;
    }
    if (robot == nullptr || move_id == 0 || (robot->leg_move.id != move_id && robot->charge_move.id != move_id)) return;
    if (robot->charge_move.id == move_id) {
        robot->charge_move = {};
        robot->charge_detail = "traffic refused its move to " + robot->charger + ": " + message;
    } else {
        robot->leg_move = {};
    }
    // What traffic refuses (a goal where a failed robot stands, say) it may refuse for long:
    // each refusal in a row doubles the wait, up to 32 times retry_ms.
    const int64_t wait = settings_.retry_us << std::min(robot->refusals++, 5);
    robot->retry_at = now + wait;
    if (!robot->queue.empty() && robot->charge_move.id == 0 && robot->leg_move.id == 0 && !robot->charging) {
        if (Task* task = find_task(robot->queue.front())) task->detail = "traffic refused its move: " + message;
    }
    if (worth_logging(static_cast<uint64_t>(robot->refusals))) {
        outbox_.log.push_back(fmt::format("{}: traffic refused move {} ({}; {} in a row); asked again in {:.0f} s",
                                          name, move_id, message, robot->refusals, seconds(wait)));
    }
}

void Dispatcher::stored(int64_t last_event_id) {
    if (last_event_id <= stored_) return;
    stored_ = last_event_id;
    unstored_.erase(unstored_.begin(), unstored_.upper_bound(stored_));
    while (!answer_when_stored_.empty() && answer_when_stored_.begin()->first <= stored_) {
        answer(answer_when_stored_.begin()->second);
        answer_when_stored_.erase(answer_when_stored_.begin());
    }
}

void Dispatcher::answer(TaskAnswer answer) {
    if (answered_.size() >= kAnswersKept) answered_.erase(answered_.begin());
    answered_[answer.request_id] = answer;
    outbox_.answers.push_back(std::move(answer));
}

std::optional<std::string> Dispatcher::station_problem(const std::string& name, const char* role) const {
    std::string stations;
    for (const traffic::LaneNode& node : lanes_->nodes()) {
        if (node.place == "station") stations += (stations.empty() ? "" : ", ") + node.name;
    }
    const auto found = lanes_->find(name);
    if (!found) {
        return fmt::format("refused: the {} \"{}\" is no place of the lane graph {}; its stations are {}", role, name,
                           lanes_->source(), stations);
    }
    const std::string& place = lanes_->node(*found).place;
    if (place != "station") {
        return fmt::format("refused: the {} \"{}\" is {}, not a station; the stations are {}", role, name,
                           place.empty() ? "a lane node" : "a " + place + " place", stations);
    }
    return std::nullopt;
}

std::optional<double> Dispatcher::travel_s(const std::string& from, const std::string& to) const {
    const auto a = lanes_->find(from), b = lanes_->find(to);
    if (!a || !b) return std::nullopt;
    const auto key = std::make_pair(*a, *b);
    auto cached = route_m_.find(key);
    if (cached == route_m_.end()) {
        const auto route = traffic::shortest_route(*lanes_, *a, *b);
        cached = route_m_.emplace(key, route ? route->length_m : -1.0).first;
    }
    if (cached->second < 0.0) return std::nullopt;
    return cached->second / settings_.speed_mps;
}

double Dispatcher::busy_until(const Robot& robot, int64_t now, std::string* at, bool* charge_first) const {
    const double load_s = seconds(settings_.loading_us), unload_s = seconds(settings_.unloading_us);
    double busy = 0.0;
    for (int64_t id : robot.queue) {
        const auto found = open_.find(id);
        if (found == open_.end()) continue;
        const Task& task = found->second;
        const double dwell_left = std::max(0.0, seconds(task.dwell_until - now));
        // A robot charges before a task it has not begun (step()).
        if (task.state == TaskState::assigned && *charge_first) {
            busy += charge_s(robot, at);
            *charge_first = false;
        }
        switch (task.state) {
            case TaskState::assigned:
            case TaskState::to_pickup:
                busy += travel_s(*at, task.pickup).value_or(0.0) + load_s +
                        travel_s(task.pickup, task.dropoff).value_or(0.0) + unload_s;
                break;
            case TaskState::loading:
                busy += dwell_left + travel_s(task.pickup, task.dropoff).value_or(0.0) + unload_s;
                break;
            case TaskState::to_dropoff:
            case TaskState::stranded: busy += travel_s(*at, task.dropoff).value_or(0.0) + unload_s; break;
            case TaskState::unloading: busy += dwell_left; break;
            default: break;
        }
        *at = task.dropoff;
    }
    return busy;
}

std::optional<double> Dispatcher::delivery_s(const Robot& robot, const Task& task, int64_t now) const {
    std::string at = robot.node;
    bool charge_first = needs_charge(robot);
    double busy = busy_until(robot, now, &at, &charge_first);
    if (charge_first) busy += charge_s(robot, &at);
    const auto to_pickup = travel_s(at, task.pickup);
    const auto carry = travel_s(task.pickup, task.dropoff);
    if (!to_pickup || !carry) return std::nullopt;
    return busy + *to_pickup + seconds(settings_.loading_us) + *carry + seconds(settings_.unloading_us);
}

bool Dispatcher::available(const Robot& robot) const {
    using State = FleetRobot::State;
    const bool answering = robot.state == State::idle || robot.state == State::moving || robot.state == State::held;
    return answering && lanes_->find(robot.node).has_value() &&
           static_cast<int>(robot.queue.size()) < settings_.queue_depth;
}

void Dispatcher::emit(Task& task, const std::string& event, TaskState state, const std::string& detail, int64_t now,
                      std::optional<TaskAnswer> answer_when_stored) {
    TaskEvent message;
    message.event_id = next_event_id_++;
    message.previous_event_id = std::exchange(last_event_sent_, message.event_id);
    message.task_id = task.id;
    message.utime = now;
    message.event = event;
    message.state = std::string(state_name(state));
    message.robot = task.robot;
    message.detail = detail;
    // The holds of its robot since its last event, while it was the robot's current task.
    if (Robot* robot = find_robot(task.robot); robot && !robot->queue.empty() && robot->queue.front() == task.id) {
        message.held_s = robot->held_s;
        robot->held_s = 0.0;
    }
    if (event == "submitted") {
        message.request_id = task.request_id;
        message.pickup = task.pickup;
        message.dropoff = task.dropoff;
        message.deadline_utime = task.deadline_utime;
    }
    task.state = state;
    task.detail = detail;
    task.updated_utime = now;
    task.held_s += message.held_s;
    task.last_event_id = message.event_id;
    if (answer_when_stored) answer_when_stored_[message.event_id] = *answer_when_stored;
    outbox_.log.push_back(fmt::format("task {}: {}{}: {}", task.id, event, task.robot.empty() ? "" : " (" + task.robot + ")",
                                      detail));
    unstored_[message.event_id] = message;
    outbox_.events.push_back(std::move(message));
}

void Dispatcher::finish(Task& task) {
    if (task.state == TaskState::delivered) {
        ++counts_.delivered;
        if (task.late_at(task.updated_utime)) ++counts_.late;
    } else {
        ++counts_.cancelled;
    }
    finished_.push_back(task);
    if (finished_.size() > kFinishedKept) finished_.pop_front();
    open_.erase(task.id);  // `task` is gone from here on
}

void Dispatcher::add(int64_t request_id, const std::string& pickup, const std::string& dropoff, double deadline_s,
                     int64_t now) {
    if (const auto known = answered_.find(request_id); known != answered_.end()) {
        outbox_.answers.push_back(known->second);  // a resend: the same answer
        return;
    }
    if (const auto known = task_of_request_.find(request_id); known != task_of_request_.end()) {
        const bool waiting = std::any_of(answer_when_stored_.begin(), answer_when_stored_.end(),
                                         [&](const auto& pending) { return pending.second.request_id == request_id; });
        if (!waiting) answer({request_id, true, known->second, fmt::format("task {} added", known->second)});
        return;  // still being stored: its answer goes out then
    }
    auto refuse = [&](std::string why) { answer({request_id, false, 0, std::move(why)}); };
    if (!ready_ || !lanes_) return refuse("refused: the dispatcher is not ready (diddy-ctl task list says why)");
    if (auto problem = station_problem(pickup, "pickup")) return refuse(*problem);
    if (auto problem = station_problem(dropoff, "dropoff")) return refuse(*problem);
    if (pickup == dropoff) return refuse("refused: pickup and dropoff are both " + pickup + ": name two stations");
    if (!(deadline_s >= 0.0) || !std::isfinite(deadline_s)) {
        return refuse(fmt::format("refused: deadline {} s: give a number of seconds > 0, or none", deadline_s));
    }
    Task task;
    task.id = last_task_id_ + 1;
    task.request_id = request_id;
    task.pickup = pickup;
    task.dropoff = dropoff;
    task.submitted_utime = now;
    task.deadline_utime = deadline_s > 0.0 ? now + static_cast<int64_t>(deadline_s * 1e6) : 0;
    if (deadline_s > 0.0) {
        // The fastest any answering robot could do it, with nothing in its queue.
        std::optional<double> fastest;
        std::string who;
        for (const auto& [name, robot] : robots_) {
            Robot empty = robot;
            empty.queue.clear();
            if (!available(empty)) continue;
            if (const auto need = delivery_s(empty, task, now); need && (!fastest || *need < *fastest)) {
                fastest = need;
                who = name + " at " + robot.node;
            }
        }
        if (fastest && *fastest > deadline_s) {
            return refuse(fmt::format("refused: the quickest robot ({}) needs about {:.0f} s to deliver {} to {} "
                                      "(lanes at speed_mps {}, loading and unloading included), more than the "
                                      "deadline's {:.0f} s: give a longer deadline",
                                      who, *fastest, pickup, dropoff, settings_.speed_mps, deadline_s));
        }
    }
    last_task_id_ = task.id;
    task_of_request_[request_id] = task.id;
    ++counts_.submitted;
    Task& stored = open_[task.id] = task;
    const std::string what = fmt::format("{} to {}{}", pickup, dropoff,
                                         deadline_s > 0.0 ? fmt::format(", within {:.0f} s", deadline_s) : "");
    emit(stored, "submitted", TaskState::queued, what, now,
         TaskAnswer{request_id, true, task.id, fmt::format("task {} added: {}", task.id, what)});
}

void Dispatcher::cancel(int64_t request_id, int64_t task_id, int64_t now) {
    if (const auto known = answered_.find(request_id); known != answered_.end()) {
        outbox_.answers.push_back(known->second);
        return;
    }
    for (const auto& [event_id, pending] : answer_when_stored_) {
        if (pending.request_id == request_id) return;  // still being stored
    }
    Task* task = find_task(task_id);
    if (task == nullptr) {
        const auto done = std::find_if(finished_.begin(), finished_.end(), [&](const Task& t) { return t.id == task_id; });
        answer({request_id, false, 0,
                done != finished_.end()
                    ? fmt::format("refused: task {} is {} already", task_id, state_name(done->state))
                    : fmt::format("refused: no open task {}: diddy-ctl task list shows the open tasks", task_id)});
        return;
    }
    std::string detail = "cancelled";
    if (Robot* robot = find_robot(task->robot)) {
        if (!robot->queue.empty() && robot->queue.front() == task->id) {
            if (carries_load(task->state)) {
                detail = fmt::format("cancelled with its load on {} (near {}): take it off by hand", robot->name,
                                     robot->node);
            }
            // A request of its own, sent until traffic answers it: traffic answers a resent id with
            // its first answer, and does nothing.
            if (robot->leg_move.id != 0) {
                robot->cancel_move = {next_event_id_++, now, false, 0, true};
                outbox_.moves.push_back({robot->name, robot->cancel_move.id, "", true});
            }
            robot->leg_move = {};
        } else {
            robot->queue.erase(std::remove(robot->queue.begin(), robot->queue.end(), task->id), robot->queue.end());
        }
    }
    emit(*task, "cancelled", TaskState::cancelled, detail, now,
         TaskAnswer{request_id, true, task_id, fmt::format("task {} {}", task_id, detail)});
    finish(*task);
}

void Dispatcher::fail(Robot& robot, int64_t now) {
    const std::vector<int64_t> queue(robot.queue.begin(), robot.queue.end());
    for (int64_t id : queue) {
        Task* task = find_task(id);
        if (task == nullptr) continue;
        if (carries_load(task->state)) {
            if (task->state != TaskState::stranded) {
                emit(*task, "stranded", TaskState::stranded,
                     fmt::format("{} failed with the load near {}: it goes on when {} answers again; diddy-ctl task "
                                 "cancel {} gives it up",
                                 robot.name, robot.node, robot.name, task->id),
                     now);
            }
            continue;
        }
        robot.queue.erase(std::remove(robot.queue.begin(), robot.queue.end(), id), robot.queue.end());
        const std::string who = task->robot;
        task->robot.clear();
        emit(*task, "unassigned", TaskState::queued,
             fmt::format("{} failed before loading it: it goes to another robot", who), now);
    }
    robot.leg_move = {};
    // It charges again, if it must, when it answers: from its battery and where it stands then.
    robot.charging = false;
    robot.charger.clear();
    robot.charge_move = {};
}

void Dispatcher::assign(int64_t now) {
    std::vector<Task*> waiting;
    for (auto& [id, task] : open_) {
        if (task.state == TaskState::queued) waiting.push_back(&task);
    }
    // The nearest deadline first, those without one after them, each in the order they came.
    std::stable_sort(waiting.begin(), waiting.end(), [](const Task* a, const Task* b) {
        return std::make_tuple(a->deadline_utime == 0, a->deadline_utime) <
               std::make_tuple(b->deadline_utime == 0, b->deadline_utime);
    });
    for (Task* task : waiting) {
        Robot* best = nullptr;
        double best_s = 0.0;
        for (auto& [name, robot] : robots_) {
            if (!available(robot)) continue;
            const auto need = delivery_s(robot, *task, now);
            if (need && (best == nullptr || *need < best_s)) {
                best = &robot;
                best_s = *need;
            }
        }
        if (best == nullptr) continue;
        task->robot = best->name;
        best->queue.push_back(task->id);
        std::string detail = fmt::format("to {}: delivered in about {:.0f} s", best->name, best_s);
        if (needs_charge(*best)) {
            detail += fmt::format(", after charging at {} ({:.2f} V)", charger_for(*best, best->node), *best->volts);
        }
        if (task->deadline_utime > 0 && now + static_cast<int64_t>(best_s * 1e6) > task->deadline_utime) {
            detail += fmt::format(", {:.0f} s after its deadline", seconds(now - task->deadline_utime) + best_s);
        }
        emit(*task, "assigned", TaskState::assigned, detail, now);
    }
}

void Dispatcher::send_move(Robot& robot, PendingMove& move, int64_t id, const std::string& place, int64_t now,
                           int64_t stay_us) {
    move = {id, now, false, stay_us};
    robot.cancel_move = {};  // the new route replaces what was cancelled
    robot.idle_since = -1;
    outbox_.moves.push_back({robot.name, move.id, place, false, stay_us / 1000});
}

bool Dispatcher::resend_unaccepted(const Robot& robot, PendingMove& move, const std::string& place, int64_t now) {
    if (move.id == 0 || move.accepted) return false;
    // Lost on the way, or its answer is: the same id again, which traffic answers as it did the
    // first time. In lockstep the robot's time runs on while traffic's answer travels.
    if (now - move.sent >= settings_.retry_us) {
        move.sent = now;
        outbox_.moves.push_back({robot.name, move.id, place, move.cancel, move.stay_us / 1000});
    }
    return true;
}

void Dispatcher::drive(Robot& robot, Task& task, const std::string& place, int64_t stay_us, int64_t now) {
    if (resend_unaccepted(robot, robot.leg_move, place, now)) return;
    if (robot.leg_move.id != 0) {
        // Traffic calls a robot idle within reach_m of its goal; its pathfinder claims the arrival
        // only once it has stopped nearer. Idle at the station, it gets much longer to do that.
        const int64_t patience = robot.node == place ? 10 * settings_.retry_us : settings_.retry_us;
        const bool given_up = robot.state == FleetRobot::State::idle && robot.idle_since >= 0 &&
                              now - robot.idle_since >= patience && now - robot.leg_move.sent >= settings_.retry_us;
        if (!given_up) return;
        outbox_.log.push_back(fmt::format("{}: idle short of {} with move {} ({}): asked again", robot.name, place,
                                          robot.leg_move.id, task.detail));
        robot.leg_move = {};
    }
    if (now < robot.retry_at) return;
    // The leg's first move has the id of the event that began the leg: a dispatcher started again
    // asks for the same move, and a robot that arrived meanwhile has claimed that id already.
    const int64_t id = robot.leg == task.last_event_id ? next_event_id_++ : task.last_event_id;
    robot.leg = task.last_event_id;
    send_move(robot, robot.leg_move, id, place, now, stay_us);
}

void Dispatcher::drive_or_stand(Robot& robot, Task& task, const std::string& station, TaskState dwell,
                                int64_t dwell_us, int64_t now) {
    if (robot.leg_move.id == 0 || robot.arrived_move != robot.leg_move.id) {
        if (settled(task)) drive(robot, task, station, dwell_us, now);  // the leg is stored: the robot may go
        return;
    }
    robot.leg_move = {};
    robot.refusals = 0;
    task.dwell_until = now + dwell_us;
    const std::string unsure = robot.arrived_certain ? "" : " (its pathfinder is unsure: " + robot.arrival_problem + ")";
    emit(task, std::string(state_name(dwell)), dwell, "at " + station + unsure, now);
}

void Dispatcher::step(Robot& robot, int64_t now) {
    using State = FleetRobot::State;
    if (robot.state == State::failed || robot.state == State::unknown) return;
    // A decision is recorded at once; what the robot does (a move, the end of a dwell) waits for
    // the receipt of the event it follows from. Several decisions may go out in one tick.
    for (int decisions = 0; decisions < 8; ++decisions) {
        while (!robot.queue.empty() && find_task(robot.queue.front()) == nullptr) robot.queue.pop_front();
        // Low on battery, it charges before it begins a task, and while it has none.
        const bool between_tasks = robot.queue.empty() || find_task(robot.queue.front())->state == TaskState::assigned;
        if (between_tasks && charge(robot, now)) return;
        if (robot.queue.empty()) return;
        Task& task = *find_task(robot.queue.front());
        switch (task.state) {
            case TaskState::assigned:
                robot.leg_move = {};
                emit(task, "to_pickup", TaskState::to_pickup, "driving to " + task.pickup, now);
                continue;
            case TaskState::to_pickup:
                return drive_or_stand(robot, task, task.pickup, TaskState::loading, settings_.loading_us, now);
            case TaskState::loading:
                if (now < task.dwell_until || !settled(task)) return;
                emit(task, "to_dropoff", TaskState::to_dropoff, "loaded; driving to " + task.dropoff, now);
                continue;
            case TaskState::to_dropoff:
                return drive_or_stand(robot, task, task.dropoff, TaskState::unloading, settings_.unloading_us, now);
            case TaskState::unloading: {
                if (now < task.dwell_until || !settled(task)) return;
                const std::string late = task.late_at(now) ? fmt::format(", {:.0f} s after its deadline",
                                                                         seconds(now - task.deadline_utime))
                                                           : "";
                emit(task, "delivered", TaskState::delivered, "at " + task.dropoff + late, now);
                finish(task);
                continue;  // on to its next task: that one's move waits for the receipt, and so for this one's
            }
            case TaskState::stranded:
                robot.leg_move = {};
                emit(task, "to_dropoff", TaskState::to_dropoff,
                     robot.name + " answers again: driving on to " + task.dropoff, now);
                continue;
            default: return;
        }
    }
}

void Dispatcher::tick(int64_t now) {
    if (!ready_ || !lanes_) return;
    assign(now);
    for (auto& [name, robot] : robots_) {
        resend_unaccepted(robot, robot.cancel_move, "", now);
        step(robot, now);
    }
    if (now - last_resend_ >= settings_.resend_us) {
        last_resend_ = now;
        for (const auto& [id, event] : unstored_) {
            if (event.utime < now) outbox_.events.push_back(event);
        }
    }
}

Outbox Dispatcher::take_outbox() { return std::exchange(outbox_, {}); }

std::vector<Task> Dispatcher::tasks() const {
    std::vector<Task> all;
    for (const auto& [id, task] : open_) all.push_back(task);
    all.insert(all.end(), finished_.begin(), finished_.end());
    return all;
}

}  // namespace diddy::dispatch
