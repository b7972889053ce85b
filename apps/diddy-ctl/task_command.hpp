#pragma once
// diddy-ctl task: the dispatcher's transport tasks (docs/tasks.md). add asks it to have a load
// taken from PICKUP to DROPOFF, cancel to drop a task; both print its answer. list prints every
// task as the dispatcher reports it.

#include "bus.hpp"

#include <chrono>
#include <cstdint>
#include <string>

namespace diddy::ctl {

struct TaskRequest {
    bool cancel = false;      // cancel task_id, else add pickup to dropoff
    std::string pickup;       // stations of the lane graph
    std::string dropoff;
    double deadline_s = 0.0;  // --deadline: deliver within this many seconds; 0 for none
    int64_t task_id = 0;
    std::chrono::milliseconds timeout{3000};
    bool json = false;
};

// 0 added or cancelled, 1 refused (the reason printed), 3 no dispatcher answered.
int run_task_command(runtime::Bus& bus, const TaskRequest& request);

// 0 printed, 3 no dispatcher reported within the timeout (it reports once a second).
// robot: only the tasks of this robot; "" for every task.
int show_tasks(runtime::Bus& bus, const std::string& robot, std::chrono::milliseconds timeout, bool json);

}  // namespace diddy::ctl
