#pragma once
// A transport task's request as DIDDY_TASK_REQUEST carries it (docs/tasks.md): ADD with its
// pickup, dropoff and deadline, or CANCEL by the task's id, each with the fields the other
// action would read left empty. diddy-ctl task and the control panel send it; one builder, so
// that a field added to task_request_t is set for both. Checking the stations and the id is the
// sender's and the dispatcher's.

#include <diddy/task_request_t.hpp>

#include <cstdint>
#include <string>

namespace diddy {

// deadline_s: seconds of the dispatcher's clock to deliver within; 0 for none.
inline task_request_t task_request_to_add(const std::string& pickup, const std::string& dropoff, double deadline_s,
                                          int64_t request_id, int64_t utime) {
    task_request_t message{};
    message.utime = utime;
    message.request_id = request_id;
    message.action = task_request_t::ADD;
    message.pickup = pickup;
    message.dropoff = dropoff;
    message.deadline_s = deadline_s;
    return message;
}

inline task_request_t task_request_to_cancel(int64_t task_id, int64_t request_id, int64_t utime) {
    task_request_t message{};
    message.utime = utime;
    message.request_id = request_id;
    message.action = task_request_t::CANCEL;
    message.task_id = task_id;
    return message;
}

}  // namespace diddy
