#pragma once
// A transport task and its states (docs/tasks.md): picked up at one station of the lane graph,
// delivered to another, optionally by a deadline. The names are those of the whiteboard's
// columns task.state and task_event.state.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace diddy::dispatch {

enum class TaskState {
    queued,      // waiting for a robot with room in its queue
    assigned,    // in a robot's queue, behind its current task
    to_pickup,   // its robot drives to the pickup station
    loading,     // its robot stands at the pickup station for loading_ms
    to_dropoff,  // its robot carries the load to the dropoff station
    unloading,   // its robot stands at the dropoff station for unloading_ms
    delivered,
    stranded,    // its robot failed with the load on it: it goes on when the robot answers again
    cancelled,
};

std::string_view state_name(TaskState state);
std::optional<TaskState> state_from_name(std::string_view name);
bool is_finished(TaskState state);  // delivered or cancelled
bool carries_load(TaskState state);  // loading, to_dropoff, unloading, stranded

struct Task {
    int64_t id = 0;
    int64_t request_id = 0;
    std::string pickup;
    std::string dropoff;
    int64_t submitted_utime = 0;
    int64_t deadline_utime = 0;  // 0: none
    int64_t updated_utime = 0;
    TaskState state = TaskState::queued;
    std::string robot;
    std::string detail;
    double held_s = 0.0;
    int64_t last_event_id = 0;  // its newest event: the next step waits until it is stored
    int64_t dwell_until = 0;    // loading and unloading: done then

    bool late_at(int64_t utime) const { return deadline_utime > 0 && utime > deadline_utime; }
};

}  // namespace diddy::dispatch
