#include "fleet_view.hpp"

#include "message_json.hpp"

#include <diddy/robot_name.hpp>
#include <diddy/traffic_state_name.hpp>

#include <algorithm>

namespace diddy::panel {

using nlohmann::json;

namespace {

// A delivered or cancelled task is done with; a stranded one still waits for its robot.
bool open_task(const task_t& task) { return task.state != "delivered" && task.state != "cancelled"; }

// The task its robot works on: the open one it drives or stands for, else the first it holds.
const task_t* current_task(const std::vector<task_t>& tasks, const std::string& robot) {
    const task_t* first_held = nullptr;
    for (const task_t& task : tasks) {
        if (task.robot != robot || !open_task(task)) continue;
        if (task.state != "assigned") return &task;
        if (!first_held) first_held = &task;
    }
    return first_held;
}

json task_json(const task_t& task, int64_t now_utime) {
    json deadline_left_s = nullptr;  // none, or one that no longer runs
    if (task.deadline_utime != 0 && open_task(task)) {
        deadline_left_s = std::max(0.0, static_cast<double>(task.deadline_utime - now_utime) / 1e6);
    }
    return {{"id", task.id},
            {"state", task.state},
            {"robot", task.robot},
            {"pickup", task.pickup},
            {"dropoff", task.dropoff},
            {"submitted_utime", task.submitted_utime},
            {"deadline_utime", task.deadline_utime},
            {"deadline_left_s", deadline_left_s},
            {"updated_utime", task.updated_utime},
            {"held_s", task.held_s},
            {"late", static_cast<bool>(task.late)},
            {"open", open_task(task)},
            {"detail", task.detail}};
}

json traffic_robot_json(const traffic_robot_t& robot) {
    return {{"state", traffic_state_name(robot.state)},
            {"node", robot.node},
            {"goal", robot.goal},
            {"move_id", robot.move_id},
            {"held_by", robot.held_by},
            {"held_s", robot.held_s},
            {"message", robot.message}};
}

json robot_battery_json(const dispatcher_robot_t& robot) {
    return {{"volts", robot.volts < 0.0 ? json(nullptr) : json(robot.volts)},
            {"charging", static_cast<bool>(robot.charging)},
            {"charger", robot.charger},
            {"tasks", robot.tasks},
            {"detail", robot.detail}};
}

}  // namespace

FleetView::Robot* FleetView::robot(const std::string& name) {
    const auto found = robots_.find(name);
    return found == robots_.end() ? nullptr : &found->second;
}

void FleetView::follow(const std::string& name) {
    // A name no robot may have (a pattern of LCM's channel filters, say) is not subscribed to.
    if (robots_.size() < kMaxRobots && robot_name_problem(name).empty()) robots_[name];
}

void FleetView::on_traffic_status(const traffic_status_t& status, int64_t now_ms) {
    traffic_ = status;
    traffic_heard_.at_ms = now_ms;
    for (const traffic_robot_t& row : status.robots) follow(row.name);
    lanes_.on_lanes_named(status.lanes);
}

void FleetView::on_dispatcher_status(const dispatcher_status_t& status, int64_t now_ms) {
    dispatcher_ = status;
    dispatcher_heard_.at_ms = now_ms;
    for (const dispatcher_robot_t& row : status.robots) follow(row.name);
}

void FleetView::on_estimate(const std::string& name, const physical_state_t& state, int64_t now_ms) {
    if (Robot* found = robot(name)) {
        found->estimate = state;
        found->estimate_heard.at_ms = now_ms;
    }
}

void FleetView::on_truth(const std::string& name, const ground_truth_t& truth, int64_t now_ms) {
    if (Robot* found = robot(name)) {
        found->truth = truth;
        found->truth_heard.at_ms = now_ms;
    }
}

void FleetView::on_route(const std::string& name, const route_t& route, int64_t now_ms) {
    if (Robot* found = robot(name)) {
        found->route = route;
        found->route_heard.at_ms = now_ms;
    }
}

std::set<std::string> FleetView::robots() const {
    std::set<std::string> names;
    for (const auto& [name, robot] : robots_) names.insert(name);
    return names;
}

json FleetView::robot_json(const std::string& name, const Robot& robot, int64_t now_ms,
                           int64_t quiet_after_ms) const {
    json traffic = nullptr, battery = nullptr, task = nullptr;
    if (traffic_) {
        for (const traffic_robot_t& row : traffic_->robots) {
            if (row.name == name) traffic = traffic_robot_json(row);
        }
    }
    if (dispatcher_) {
        for (const dispatcher_robot_t& row : dispatcher_->robots) {
            if (row.name == name) battery = robot_battery_json(row);
        }
        if (const task_t* current = current_task(dispatcher_->tasks, name)) {
            task = task_json(*current, dispatcher_->utime);
        }
    }
    return {{"name", name},
            {"estimate", robot.estimate ? estimate_json(*robot.estimate) : json(nullptr)},
            {"truth", robot.truth ? truth_json(*robot.truth) : json(nullptr)},
            {"planned_route", robot.route ? planned_route_json(*robot.route) : json(nullptr)},
            {"traffic", traffic},
            {"task", task},
            {"battery", battery},
            {"sources",
             {{"estimate", robot.estimate_heard.to_json(now_ms, quiet_after_ms)},
              {"truth", robot.truth_heard.to_json(now_ms, quiet_after_ms)},
              {"planned_route", robot.route_heard.to_json(now_ms, std::max(quiet_after_ms, kStatusQuietMs))}}}};
}

json FleetView::to_json(int64_t now_ms, int64_t quiet_after_ms) const {
    if (!heard()) return nullptr;
    const int64_t status_quiet_ms = std::max(quiet_after_ms, kStatusQuietMs);  // both report once a second
    json robots = json::array();
    for (const auto& [name, robot] : robots_) robots.push_back(robot_json(name, robot, now_ms, quiet_after_ms));
    json tasks = json::array();
    json counts = nullptr;
    json dispatcher = nullptr;
    if (dispatcher_) {
        int64_t open = 0;
        for (const task_t& task : dispatcher_->tasks) {
            tasks.push_back(task_json(task, dispatcher_->utime));
            if (open_task(task)) ++open;
        }
        counts = {{"open", open},
                  {"submitted", dispatcher_->submitted},
                  {"delivered", dispatcher_->delivered},
                  {"late", dispatcher_->late},
                  {"cancelled", dispatcher_->cancelled}};
        dispatcher = {{"dispatcher", dispatcher_->dispatcher},
                      {"utime", dispatcher_->utime},
                      {"ready", static_cast<bool>(dispatcher_->ready)},
                      {"message", dispatcher_->message},
                      {"whiteboard", dispatcher_->whiteboard},
                      {"unstored_events", dispatcher_->unstored_events}};
        dispatcher.update(dispatcher_heard_.to_json(now_ms, status_quiet_ms));
    }
    json traffic = nullptr;
    if (traffic_) {
        traffic = {{"traffic", traffic_->traffic},
                   {"lanes", traffic_->lanes},
                   {"recovering", static_cast<bool>(traffic_->recovering)},
                   {"moves", traffic_->moves},
                   {"arrivals", traffic_->arrivals},
                   {"deadlocks", traffic_->deadlocks},
                   {"deadlock_free_up_to", traffic_->deadlock_free_up_to}};
        traffic.update(traffic_heard_.to_json(now_ms, status_quiet_ms));
    }
    return {{"traffic", traffic}, {"dispatcher", dispatcher}, {"robots", robots},
            {"tasks", tasks},     {"counts", counts},         {"lanes", lanes_.to_json()}};
}

}  // namespace diddy::panel
