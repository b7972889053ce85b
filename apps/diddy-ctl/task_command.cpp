#include "task_command.hpp"

#include "ask.hpp"
#include "exit_codes.hpp"
#include "output.hpp"

#include <diddy/channels.hpp>
#include <diddy/dispatcher_status_t.hpp>
#include <diddy/random_id.hpp>
#include <diddy/task_reply_t.hpp>
#include <diddy/task_request_message.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <vector>

namespace diddy::ctl {
namespace {

// Unstamped (utime 0), as diddy-ctl's other requests: the dispatcher goes by its own clock.
task_request_t message_of(const TaskRequest& request) {
    return request.cancel ? task_request_to_cancel(request.task_id, random_id(), 0)
                          : task_request_to_add(request.pickup, request.dropoff, request.deadline_s, random_id(), 0);
}

nlohmann::json to_json(const task_t& task) {
    return {{"id", task.id}, {"state", task.state}, {"robot", task.robot}, {"pickup", task.pickup},
            {"dropoff", task.dropoff}, {"submitted_utime", task.submitted_utime},
            {"deadline_utime", task.deadline_utime}, {"updated_utime", task.updated_utime}, {"held_s", task.held_s},
            {"late", static_cast<bool>(task.late)}, {"detail", task.detail}};
}

nlohmann::json to_json(const dispatcher_robot_t& robot) {
    return {{"name", robot.name},
            {"volts", robot.volts < 0.0 ? nlohmann::json() : nlohmann::json(robot.volts)},
            {"charging", static_cast<bool>(robot.charging)}, {"charger", robot.charger}, {"tasks", robot.tasks},
            {"detail", robot.detail}};
}

nlohmann::json to_json(const dispatcher_status_t& status) {
    nlohmann::json tasks = nlohmann::json::array();
    for (const auto& task : status.tasks) tasks.push_back(to_json(task));
    nlohmann::json robots = nlohmann::json::array();
    for (const auto& robot : status.robots) robots.push_back(to_json(robot));
    return {{"dispatcher", status.dispatcher}, {"utime", status.utime}, {"ready", static_cast<bool>(status.ready)},
            {"message", status.message}, {"whiteboard", status.whiteboard},
            {"stored_event_id", status.stored_event_id}, {"unstored_events", status.unstored_events},
            {"submitted", status.submitted}, {"delivered", status.delivered}, {"late", status.late},
            {"cancelled", status.cancelled}, {"tasks", tasks}, {"robots", robots}};
}

// A delivered or cancelled task's deadline no longer runs.
bool finished(const std::string& state) {
    return state == "delivered" || state == "cancelled";
}

// The seconds left on the dispatcher's clock (the status's utime: simulated time in lockstep),
// "late", or "-" for no deadline or one that no longer runs.
std::string deadline_text(const task_t& task, int64_t now_utime) {
    if (task.late) return "late";
    if (task.deadline_utime == 0 || finished(task.state)) return "-";
    const double left_s = static_cast<double>(task.deadline_utime - now_utime) / 1e6;
    if (left_s <= 0.0) return "late";  // past it: the dispatcher says so in its next report
    char text[32];
    std::snprintf(text, sizeof text, "%.0f", left_s);
    return text;
}

void print_tasks(const dispatcher_status_t& status) {
    std::cout << status.dispatcher << ": " << (status.ready ? "ready" : "not ready: " + status.message)
              << "; tasks in " << status.whiteboard << "; " << status.submitted << " submitted, " << status.delivered
              << " delivered, " << status.late << " late, " << status.cancelled << " cancelled";
    if (status.unstored_events > 0) std::cout << " (" << status.unstored_events << " events not stored yet)";
    std::cout << "\n";
    char line[320];
    std::snprintf(line, sizeof line, "%-8s %-10s %-10s %-16s %-16s %8s %8s  %s\n", "ID", "STATE", "ROBOT", "PICKUP",
                  "DROPOFF", "HELD-S", "DEADLINE", "DETAIL");
    std::cout << line;
    for (const auto& task : status.tasks) {
        std::snprintf(line, sizeof line, "%-8lld %-10s %-10s %-16s %-16s %8.1f %8s  %s\n",
                      static_cast<long long>(task.id), task.state.c_str(),
                      task.robot.empty() ? "-" : task.robot.c_str(), task.pickup.c_str(), task.dropoff.c_str(),
                      task.held_s, deadline_text(task, status.utime).c_str(), task.detail.c_str());
        std::cout << line;
    }
    if (status.robots.empty()) return;
    std::snprintf(line, sizeof line, "\n%-10s %9s %6s  %s\n", "ROBOT", "BATTERY-V", "TASKS", "CHARGING");
    std::cout << line;
    for (const auto& robot : status.robots) {
        char volts[32] = "-";
        if (robot.volts >= 0.0) std::snprintf(volts, sizeof volts, "%.2f", robot.volts);
        std::snprintf(line, sizeof line, "%-10s %9s %6d  %s\n", robot.name.c_str(), volts, robot.tasks,
                      robot.charging ? robot.detail.c_str() : "-");
        std::cout << line;
    }
}

}  // namespace

int run_task_command(runtime::Bus& bus, const TaskRequest& request) {
    const auto message = message_of(request);
    // The dispatcher answers an add or a cancel only once the whiteboard has stored it: seconds
    // when diddy-dbwriter is busy (docs/tasks.md).
    const auto wait = std::max(request.timeout, std::chrono::milliseconds(5000));
    const auto reply = first<task_reply_t>(
        bus, channel::task_reply, wait,
        [&](const task_reply_t& candidate) { return candidate.request_id == message.request_id; },
        [&] { bus.publish(channel::task_request, message); });
    if (!reply) {
        std::cerr << "diddy-ctl: no dispatcher answered on " << channel::task_reply << " within " << seconds_text(wait)
                  << "; is one running (diddy-ctl list), on the same --lcm-url? It needs the traffic component and "
                     "diddy-dbwriter running (docs/tasks.md)\n";
        return kNoAnswer;
    }
    if (request.json) {
        std::cout << json_text({{"accepted", static_cast<bool>(reply->accepted)}, {"task_id", reply->task_id},
                                {"message", reply->message}, {"request_id", message.request_id}})
                  << "\n";
    } else {
        (reply->accepted ? std::cout : std::cerr) << (reply->accepted ? "" : "diddy-ctl: ") << reply->message << "\n";
    }
    return reply->accepted ? 0 : kRefused;
}

int show_tasks(runtime::Bus& bus, const std::string& robot, std::chrono::milliseconds timeout, bool json) {
    const auto wait = std::max(timeout, std::chrono::milliseconds(1500));  // it reports once a second
    auto status = first<dispatcher_status_t>(bus, channel::dispatcher_status, wait,
                                             [](const dispatcher_status_t&) { return true; });
    if (!status) {
        std::cerr << "diddy-ctl: no dispatcher reported on " << channel::dispatcher_status << " within "
                  << seconds_text(wait) << "; is one running (diddy-ctl list), on the same --lcm-url?\n";
        return kNoAnswer;
    }
    if (!robot.empty()) {
        std::erase_if(status->tasks, [&](const task_t& task) { return task.robot != robot; });
        status->n_tasks = static_cast<int32_t>(status->tasks.size());
        std::erase_if(status->robots, [&](const dispatcher_robot_t& row) { return row.name != robot; });
        status->n_robots = static_cast<int32_t>(status->robots.size());
    }
    if (json) {
        std::cout << json_text(to_json(*status)) << "\n";
    } else {
        print_tasks(*status);
    }
    return 0;
}

}  // namespace diddy::ctl
