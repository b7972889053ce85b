#include "recovered_tasks.hpp"

#include "task_reader.hpp"

namespace diddy::dispatch {

namespace {

std::optional<Task> task_from(const whiteboard::StoredTask& stored) {
    const auto state = state_from_name(stored.state);
    if (!state) return std::nullopt;
    Task task;
    task.id = stored.id;
    task.request_id = stored.request_id;
    task.pickup = stored.pickup;
    task.dropoff = stored.dropoff;
    task.submitted_utime = stored.submitted_utime;
    task.deadline_utime = stored.deadline_utime;
    task.updated_utime = stored.updated_utime;
    task.state = *state;
    task.robot = stored.robot;
    task.detail = stored.detail;
    task.held_s = stored.held_s;
    task.last_event_id = stored.last_event_id;
    return task;
}

}  // namespace

RecoveredTasks read_tasks(const std::filesystem::path& whiteboard, std::vector<std::string>* skipped) {
    whiteboard::TaskReader reader(whiteboard);
    const whiteboard::StoredTasks stored = reader.read();
    RecoveredTasks tasks;
    for (const auto* list : {&stored.open, &stored.finished}) {
        for (const whiteboard::StoredTask& row : *list) {
            if (auto task = task_from(row)) {
                (list == &stored.open ? tasks.open : tasks.finished).push_back(std::move(*task));
            } else if (skipped != nullptr) {
                skipped->push_back("task " + std::to_string(row.id) + " (state \"" + row.state + "\")");
            }
        }
    }
    tasks.task_of_request = stored.task_of_request;
    tasks.last_task_id = stored.last_task_id;
    tasks.last_event_id = stored.last_event_id;
    tasks.counts = {stored.submitted, stored.delivered, stored.late, stored.cancelled};
    return tasks;
}

}  // namespace diddy::dispatch
