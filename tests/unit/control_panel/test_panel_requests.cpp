// What the page may ask, checked before anything goes on the bus.

#include "panel_requests.hpp"

#include <diddy/command_t.hpp>
#include <diddy/sim_obstacle_t.hpp>
#include <diddy/task_request_t.hpp>

#include <catch2/catch.hpp>

using namespace diddy::panel;
using Catch::Matchers::Contains;

namespace {

const ArenaBounds arena{0.0, 0.0, 10.0, 8.0};

BusView bus() {
    BusView view;
    view.components_by_host["sim"] = {"robot", "pathfinder", "control_panel"};
    view.components_by_host["robot"] = {"thunderborg"};
    view.libraries = {"/build/components/robot.so", "/build/components/hw/xloborg.so"};
    view.own_host = "sim";
    view.own_instance = "control_panel";
    return view;
}

std::string route_refusal(const std::string& body) {
    const auto checked = check_route_request(body, arena);
    CHECK_FALSE(checked.request.has_value());
    return checked.refusal;
}

std::string host_refusal(const std::string& body) {
    const auto checked = check_host_request(body, bus());
    CHECK_FALSE(checked.request.has_value());
    return checked.refusal;
}

}  // namespace

TEST_CASE("route request: goto, append and cancel inside the arena are accepted", "[requests]") {
    const auto go = check_route_request(R"({"action": "goto", "x": 2.5, "y": 3.5})", arena);
    REQUIRE(go.request.has_value());
    CHECK(int(go.request->action) == int(diddy::command_t::GOTO));
    CHECK(go.request->x == 2.5);
    CHECK(go.request->y == 3.5);
    const auto append = check_route_request(R"({"action": "append", "x": 10, "y": 0})", arena);  // the edges count
    REQUIRE(append.request.has_value());
    CHECK(int(append.request->action) == int(diddy::command_t::APPEND));
    const auto cancel = check_route_request(R"({"action": "cancel"})", arena);
    REQUIRE(cancel.request.has_value());
    CHECK(int(cancel.request->action) == int(diddy::command_t::CANCEL));
}

TEST_CASE("route request: a point outside the arena is refused with the arena's bounds", "[requests]") {
    CHECK_THAT(route_refusal(R"({"action": "goto", "x": 12, "y": 3})"),
               Contains("(12, 3) is outside the arena") && Contains("x from 0 to 10 m and y from 0 to 8 m"));
    CHECK_THAT(route_refusal(R"({"action": "append", "x": 1, "y": -0.01})"), Contains("outside the arena"));
    CHECK_THAT(route_refusal(R"({"action": "goto", "x": 1, "y": 8.5})"), Contains("arena_* keys"));
}

TEST_CASE("route request: numbers that are not finite numbers of metres are refused", "[requests]") {
    CHECK_THAT(route_refusal(R"({"action": "goto", "x": "2", "y": 3})"), Contains("x must be a number of metres") && Contains("\"2\""));
    CHECK_THAT(route_refusal(R"({"action": "goto", "x": 2})"), Contains("y must be a number") && Contains("got nothing"));
    CHECK_THAT(route_refusal(R"({"action": "goto", "x": 1e999, "y": 3})"), Contains("number overflow parsing '1e999'"));
    CHECK_THAT(route_refusal(R"({"action": "goto", "x": null, "y": 3})"), Contains("x must be a number"));
    // JSON has no NaN: the text is no JSON at all.
    CHECK_THAT(route_refusal(R"({"action": "goto", "x": NaN, "y": 3})"), Contains("not a JSON object"));
}

TEST_CASE("route request: what is not a JSON object with a known action is refused", "[requests]") {
    CHECK_THAT(route_refusal("goto 2 3"), Contains("not a JSON object") && Contains(R"({"action": "goto")"));
    CHECK_THAT(route_refusal("[1, 2]"), Contains("not a JSON object (a JSON array)"));
    CHECK_THAT(route_refusal(""), Contains("not a JSON object"));
    CHECK_THAT(route_refusal(R"({"action": "fly", "x": 1, "y": 1})"), Contains("\"fly\" is not one of goto, append, cancel"));
    CHECK_THAT(route_refusal(R"({"action": 1, "x": 1, "y": 1})"), Contains("action must be a string"));
    CHECK_THAT(route_refusal(R"({"x": 1, "y": 1})"), Contains("\"\" is not one of"));
}

TEST_CASE("host request: a verb on a component that exists is accepted", "[requests]") {
    for (const char* verb : {"start", "stop", "reload", "isolate", "uninstall"}) {
        const auto checked = check_host_request(std::string(R"({"host": "sim", "verb": ")") + verb +
                                                    R"(", "component": "robot"})",
                                                bus());
        REQUIRE(checked.request.has_value());
        CHECK(checked.request->host == "sim");
        CHECK(checked.request->verb == verb);
        CHECK(checked.request->component == "robot");
    }
    const auto install =
        check_host_request(R"({"host": "robot", "verb": "install", "path": "/build/components/hw/xloborg.so"})", bus());
    REQUIRE(install.request.has_value());
    CHECK(install.request->path == "/build/components/hw/xloborg.so");
    CHECK(install.request->component.empty());
}

TEST_CASE("host request: unknown verbs, hosts and components are refused with what exists", "[requests]") {
    CHECK_THAT(host_refusal(R"({"host": "sim", "verb": "explode", "component": "robot"})"),
               Contains("verb \"explode\" is not one the host knows") && Contains("start, stop, reload, isolate, uninstall or install"));
    CHECK_THAT(host_refusal(R"({"host": "sim", "verb": "list"})"), Contains("verb \"list\""));
    CHECK_THAT(host_refusal(R"({"host": "lab", "verb": "stop", "component": "robot"})"),
               Contains("host \"lab\" is not on the bus") && Contains("robot, sim"));
    CHECK_THAT(host_refusal(R"({"verb": "stop", "component": "robot"})"), Contains("no host given"));
    CHECK_THAT(host_refusal(R"({"host": "sim", "verb": "stop", "component": "robott"})"),
               Contains("host sim has no component \"robott\"") && Contains("control_panel, pathfinder, robot"));
    CHECK_THAT(host_refusal(R"({"host": "sim", "verb": "stop"})"), Contains("no component given"));
    CHECK_THAT(host_refusal(R"({"host": "sim", "verb": "stop", "component": 7})"), Contains("component must be a string"));
    CHECK_THAT(host_refusal(R"({"host": ")" + std::string(300, 'h') + R"(", "verb": "stop", "component": "robot"})"),
               Contains("host is 300 characters long: at most 256"));
}

TEST_CASE("host request: install takes only a library of the list", "[requests]") {
    CHECK_THAT(host_refusal(R"({"host": "sim", "verb": "install", "path": "/tmp/evil.so"})"),
               Contains("\"/tmp/evil.so\" is not in the install list"));
    CHECK_THAT(host_refusal(R"({"host": "sim", "verb": "install"})"), Contains("no library given"));
    // A driver left out of a simulation's list: the refusal says why.
    BusView view = bus();
    view.libraries.erase("/build/components/hw/xloborg.so");
    view.left_out = "left out: xloborg.so, the hardware drivers (hw/) and the fake world (fakes/), since host sim runs";
    const auto checked = check_host_request(R"({"host": "sim", "verb": "install", "path": "/build/components/hw/xloborg.so"})", view);
    CHECK_FALSE(checked.request);
    CHECK_THAT(checked.refusal, Contains("is not in the install list") && Contains("; left out: xloborg.so"));
}

TEST_CASE("host request: the panel does not stop, reload or uninstall itself", "[requests]") {
    CHECK_THAT(host_refusal(R"({"host": "sim", "verb": "stop", "component": "control_panel"})"),
               Contains("the panel cannot stop itself") && Contains("use diddy-ctl stop control_panel"));
    CHECK_THAT(host_refusal(R"({"host": "sim", "verb": "reload", "component": "control_panel"})"),
               Contains("cannot reload itself"));
    // Isolating is a reload into a child host: the page would go with it as well.
    CHECK_THAT(host_refusal(R"({"host": "sim", "verb": "isolate", "component": "control_panel"})"),
               Contains("the panel cannot isolate itself") && Contains("use diddy-ctl isolate control_panel"));
    // Another host's panel is another component.
    BusView view = bus();
    view.components_by_host["robot"].insert("control_panel");
    CHECK(check_host_request(R"({"host": "robot", "verb": "stop", "component": "control_panel"})", view).request);
}

TEST_CASE("obstacle request: add with four corners, remove by name, clear", "[requests]") {
    const auto add = check_obstacle_request(R"({"action": "add", "x_min": 3, "y_min": 0.5, "x_max": 3.4, "y_max": 1.5})");
    REQUIRE(add.request);
    CHECK(add.request->action == int8_t{diddy::sim_obstacle_t::ADD});
    CHECK(add.request->name.empty());  // the simulator names it
    CHECK(add.request->x_min == 3.0);
    CHECK(add.request->y_max == 1.5);
    const auto named = check_obstacle_request(
        R"({"action": "add", "name": "crate", "x_min": 3, "y_min": 0.5, "x_max": 3.4, "y_max": 1.5})");
    REQUIRE(named.request);
    CHECK(named.request->name == "crate");
    const auto remove = check_obstacle_request(R"({"action": "remove", "name": "crate"})");
    REQUIRE(remove.request);
    CHECK(remove.request->action == int8_t{diddy::sim_obstacle_t::REMOVE});
    CHECK(remove.request->name == "crate");
    const auto clear = check_obstacle_request(R"({"action": "clear"})");
    REQUIRE(clear.request);
    CHECK(clear.request->action == int8_t{diddy::sim_obstacle_t::CLEAR});
}

TEST_CASE("obstacle request: what the simulator could not take is refused with the fix", "[requests]") {
    const auto refusal = [](const std::string& body) {
        const auto checked = check_obstacle_request(body);
        CHECK_FALSE(checked.request.has_value());
        return checked.refusal;
    };
    CHECK_THAT(refusal(R"({"action": "add", "x_min": 3, "y_min": 0.5, "x_max": 3.4})"),
               Contains("y_max must be a number of metres") && Contains("got nothing"));
    CHECK_THAT(refusal(R"({"action": "add", "x_min": "3", "y_min": 0.5, "x_max": 3.4, "y_max": 1})"),
               Contains("x_min must be a number"));
    CHECK_THAT(refusal(R"({"action": "add", "x_min": 1e999, "y_min": 0.5, "x_max": 3.4, "y_max": 1})"),
               Contains("not a JSON object"));
    CHECK_THAT(refusal(R"({"action": "remove"})"), Contains("remove needs the obstacle's name"));
    CHECK_THAT(refusal(R"({"action": "move"})"), Contains("\"move\" is not one of add, remove, clear"));
    CHECK_THAT(refusal(R"({"action": "remove", "name": 7})"), Contains("name must be a string"));
    CHECK_THAT(refusal("[1, 2]"), Contains("not a JSON object"));
}

TEST_CASE("panel requests: a task to add, checked against the lane graph's stations", "[requests][task]") {
    const std::vector<std::string> stations{"dock-1", "shelf-3-high", "shelf-5-low"};
    const auto added = check_task_request(R"({"action": "add", "pickup": "dock-1", "dropoff": "shelf-3-high",
                                              "deadline_s": 900})",
                                          stations);
    REQUIRE(added.request.has_value());
    CHECK(int(added.request->action) == int(diddy::task_request_t::ADD));
    CHECK(added.request->pickup == "dock-1");
    CHECK(added.request->dropoff == "shelf-3-high");
    CHECK(added.request->deadline_s == 900.0);
    const auto no_deadline =
        check_task_request(R"({"action": "add", "pickup": "dock-1", "dropoff": "shelf-5-low", "deadline_s": null})",
                           stations);
    REQUIRE(no_deadline.request.has_value());
    CHECK(no_deadline.request->deadline_s == 0.0);
    // Without a lane graph read, any name goes: the dispatcher says which are stations.
    CHECK(check_task_request(R"({"action": "add", "pickup": "a", "dropoff": "b"})", {}).request.has_value());

    const auto refusal = [&](const std::string& body) {
        const auto checked = check_task_request(body, stations);
        CHECK_FALSE(checked.request.has_value());
        return checked.refusal;
    };
    CHECK_THAT(refusal(R"({"action": "add", "pickup": "dock-9", "dropoff": "shelf-3-high"})"),
               Contains("pickup \"dock-9\" is not a station") && Contains("dock-1, shelf-3-high, shelf-5-low"));
    CHECK_THAT(refusal(R"({"action": "add", "pickup": "dock-1"})"), Contains("no dropoff given"));
    CHECK_THAT(refusal(R"({"action": "add", "pickup": "dock-1", "dropoff": "dock-1"})"),
               Contains("both dock-1") && Contains("another station"));
    CHECK_THAT(refusal(R"({"action": "add", "pickup": "dock-1", "dropoff": "shelf-5-low", "deadline_s": -5})"),
               Contains("deadline_s must be a number of seconds") && Contains("-5"));
    CHECK_THAT(refusal(R"({"action": "add", "pickup": "dock-1", "dropoff": "shelf-5-low", "deadline_s": "soon"})"),
               Contains("\"soon\""));
    CHECK_THAT(refusal(R"({"action": "move"})"), Contains("\"move\" is not one of add, cancel"));
    CHECK_THAT(refusal("[1]"), Contains("not a JSON object") && Contains("\"pickup\": \"dock-1\""));
}

TEST_CASE("panel requests: a task to cancel, by its id", "[requests][task]") {
    const auto cancelled = check_task_request(R"({"action": "cancel", "task_id": 7})", {});
    REQUIRE(cancelled.request.has_value());
    CHECK(int(cancelled.request->action) == int(diddy::task_request_t::CANCEL));
    CHECK(cancelled.request->task_id == 7);
    for (const char* body : {R"({"action": "cancel"})", R"({"action": "cancel", "task_id": 0})",
                             R"({"action": "cancel", "task_id": "7"})", R"({"action": "cancel", "task_id": 2.5})"}) {
        const auto checked = check_task_request(body, {});
        CHECK_FALSE(checked.request.has_value());
        CHECK_THAT(checked.refusal, Contains("cancel needs task_id") && Contains("the task list's ID"));
    }
}
