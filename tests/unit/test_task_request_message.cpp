// The one task_request_t builder of diddy-ctl task and the control panel: each action with its
// own fields, the other action's left empty, so that the dispatcher reads no stale value.
#include <diddy/task_request_message.hpp>

#include <catch2/catch.hpp>

TEST_CASE("a task request to add carries the stations and the deadline, and no task id") {
    const diddy::task_request_t add = diddy::task_request_to_add("dock-1", "shelf-3-high", 900.0, 41, 1'000'000);
    CHECK(int(add.action) == int(diddy::task_request_t::ADD));
    CHECK(add.request_id == 41);
    CHECK(add.utime == 1'000'000);
    CHECK(add.pickup == "dock-1");
    CHECK(add.dropoff == "shelf-3-high");
    CHECK(add.deadline_s == 900.0);
    CHECK(add.task_id == 0);
}

TEST_CASE("a task request to cancel carries the task's id, and no stations nor deadline") {
    const diddy::task_request_t cancel = diddy::task_request_to_cancel(7, 42, 0);
    CHECK(int(cancel.action) == int(diddy::task_request_t::CANCEL));
    CHECK(cancel.request_id == 42);
    CHECK(cancel.utime == 0);
    CHECK(cancel.task_id == 7);
    CHECK(cancel.pickup.empty());
    CHECK(cancel.dropoff.empty());
    CHECK(cancel.deadline_s == 0.0);
}
