// A fleet as the page shows it: traffic's robots, their own channels, the dispatcher's tasks and
// batteries, and the lane graph's stations.

#include "fleet_view.hpp"
#include "panel_model.hpp"

#include <catch2/catch.hpp>

#include <algorithm>

using namespace diddy::panel;
using nlohmann::json;
using Catch::Matchers::Contains;

namespace {

diddy::traffic_robot_t traffic_robot(const std::string& name, int8_t state, const std::string& goal = "",
                                     const std::string& held_by = "") {
    diddy::traffic_robot_t robot{};
    robot.name = name;
    robot.state = state;
    robot.node = "road-2";
    robot.goal = goal;
    robot.held_by = held_by;
    robot.held_s = held_by.empty() ? 0.0 : 2.5;
    return robot;
}

diddy::traffic_status_t traffic_status(const std::string& lanes = "") {
    diddy::traffic_status_t status{};
    status.traffic = "traffic";
    status.lanes = lanes;
    status.robots = {traffic_robot("r1", diddy::traffic_robot_t::MOVING, "shelf-3-high"),
                     traffic_robot("r2", diddy::traffic_robot_t::HELD, "dock-1", "r1")};
    status.n_robots = 2;
    return status;
}

diddy::task_t task(int64_t id, const std::string& state, const std::string& robot, int64_t deadline_utime = 0) {
    diddy::task_t task{};
    task.id = id;
    task.state = state;
    task.robot = robot;
    task.pickup = "dock-1";
    task.dropoff = "shelf-3-high";
    task.deadline_utime = deadline_utime;
    return task;
}

diddy::dispatcher_status_t dispatcher_status() {
    diddy::dispatcher_status_t status{};
    status.utime = 100'000'000;
    status.dispatcher = "dispatcher";
    status.ready = true;
    status.submitted = 4;
    status.delivered = 1;
    status.late = 1;
    status.tasks = {task(2, "assigned", "r1"), task(3, "to_pickup", "r1", 160'000'000), task(4, "queued", ""),
                    task(1, "delivered", "r2", 90'000'000)};
    status.n_tasks = 4;
    diddy::dispatcher_robot_t r1{};
    r1.name = "r1";
    r1.volts = 11.2;
    r1.tasks = 2;
    diddy::dispatcher_robot_t r2{};
    r2.name = "r2";
    r2.volts = 10.1;
    r2.charging = true;
    r2.charger = "bay-1";
    r2.detail = "charging at bay-1";
    diddy::dispatcher_robot_t r3{};
    r3.name = "r3";  // only the dispatcher names it, no battery heard yet
    r3.volts = -1.0;
    status.robots = {r1, r2, r3};
    status.n_robots = 3;
    return status;
}

const json* robot_row(const json& fleet, const std::string& name) {
    for (const json& row : fleet["robots"]) {
        if (row["name"] == name) return &row;
    }
    FAIL("no robot " << name << " in " << fleet["robots"].dump());
    return nullptr;
}

}  // namespace

TEST_CASE("fleet view: nothing until traffic or the dispatcher is heard", "[fleet]") {
    FleetView fleet;
    CHECK_FALSE(fleet.heard());
    CHECK(fleet.to_json(1000, 1000).is_null());
    fleet.on_estimate("r1", diddy::physical_state_t{}, 1000);  // a robot no status named: ignored
    CHECK(fleet.robots().empty());
    CHECK(fleet.to_json(1000, 1000).is_null());
}

TEST_CASE("fleet view: traffic's robots with their state, goal and poses", "[fleet]") {
    FleetView fleet;
    fleet.on_traffic_status(traffic_status(), 1000);
    CHECK(fleet.robots() == std::set<std::string>{"r1", "r2"});
    diddy::physical_state_t estimate{};
    estimate.x = 2.0;
    estimate.y = 1.0;
    estimate.bearing_deg = 90.0;
    fleet.on_estimate("r1", estimate, 1100);
    diddy::ground_truth_t truth{};
    truth.x = 2.05;
    truth.y = 1.0;
    fleet.on_truth("r1", truth, 1100);
    diddy::route_t route{};
    route.state = diddy::route_t::PLANNED;
    route.points = {{2.0, 1.0}, {4.0, 1.0}};
    route.n_points = 2;
    fleet.on_route("r1", route, 1100);

    const json state = fleet.to_json(1200, 1000);
    CHECK(state["traffic"]["traffic"] == "traffic");
    CHECK(state["traffic"]["quiet"] == false);
    CHECK(state["dispatcher"].is_null());
    CHECK(state["tasks"].empty());
    const json& r1 = *robot_row(state, "r1");
    CHECK(r1["traffic"]["state"] == "moving");
    CHECK(r1["traffic"]["goal"] == "shelf-3-high");
    CHECK(r1["estimate"]["x"] == 2.0);
    CHECK(r1["truth"]["x"] == 2.05);
    CHECK(r1["planned_route"]["state"] == "PLANNED");
    CHECK(r1["planned_route"]["points"].size() == 2);
    CHECK(r1["sources"]["estimate"]["quiet"] == false);
    CHECK(r1["task"].is_null());
    CHECK(r1["battery"].is_null());
    const json& r2 = *robot_row(state, "r2");
    CHECK(r2["traffic"]["state"] == "held");
    CHECK(r2["traffic"]["held_by"] == "r1");
    CHECK(r2["estimate"].is_null());
    CHECK(r2["sources"]["estimate"]["quiet"] == true);

    // Quiet once not heard: the robot's channels after quiet_after_ms, traffic after 3 s.
    const json later = fleet.to_json(2500, 1000);
    CHECK((*robot_row(later, "r1"))["sources"]["estimate"]["quiet"] == true);
    CHECK(later["traffic"]["quiet"] == false);
    CHECK(fleet.to_json(4500, 1000)["traffic"]["quiet"] == true);
}

TEST_CASE("fleet view: a name no robot may have is not followed", "[fleet]") {
    FleetView fleet;
    diddy::traffic_status_t status = traffic_status();
    status.robots.push_back(traffic_robot("DIDDY_.*", diddy::traffic_robot_t::IDLE));
    status.robots.push_back(traffic_robot("", diddy::traffic_robot_t::IDLE));
    status.n_robots = static_cast<int32_t>(status.robots.size());
    fleet.on_traffic_status(status, 1000);
    CHECK(fleet.robots() == std::set<std::string>{"r1", "r2"});
}

TEST_CASE("fleet view: the dispatcher's tasks, each robot's current task and battery", "[fleet]") {
    FleetView fleet;
    fleet.on_traffic_status(traffic_status(), 1000);
    fleet.on_dispatcher_status(dispatcher_status(), 1000);
    CHECK(fleet.robots() == std::set<std::string>{"r1", "r2", "r3"});
    const json state = fleet.to_json(1000, 1000);

    REQUIRE(state["tasks"].size() == 4);
    CHECK(state["tasks"][1]["id"] == 3);
    CHECK(state["tasks"][1]["deadline_left_s"] == 60.0);
    CHECK(state["tasks"][1]["open"] == true);
    CHECK(state["tasks"][0]["deadline_left_s"].is_null());  // none
    CHECK(state["tasks"][3]["deadline_left_s"].is_null());  // delivered: it no longer runs
    CHECK(state["tasks"][3]["open"] == false);
    CHECK(state["counts"] == json{{"open", 3}, {"submitted", 4}, {"delivered", 1}, {"late", 1}, {"cancelled", 0}});
    CHECK(state["dispatcher"]["ready"] == true);

    const json& r1 = *robot_row(state, "r1");
    CHECK(r1["task"]["id"] == 3);  // the one it drives for, not the one queued behind it
    CHECK(r1["battery"]["volts"] == 11.2);
    CHECK(r1["battery"]["charging"] == false);
    const json& r2 = *robot_row(state, "r2");
    CHECK(r2["task"].is_null());  // its only task is delivered
    CHECK(r2["battery"]["charging"] == true);
    CHECK(r2["battery"]["charger"] == "bay-1");
    const json& r3 = *robot_row(state, "r3");
    CHECK(r3["battery"]["volts"].is_null());
    CHECK(r3["traffic"].is_null());
}

TEST_CASE("fleet view: the lane graph's stations from the file traffic names", "[fleet]") {
    FleetView fleet;
    fleet.on_traffic_status(traffic_status(MAPS_DIR "/warehouse.lanes.toml"), 1000);
    const auto stations = fleet.stations();
    CHECK(std::find(stations.begin(), stations.end(), "dock-1") != stations.end());
    CHECK(std::find(stations.begin(), stations.end(), "shelf-3-high") != stations.end());
    CHECK(std::find(stations.begin(), stations.end(), "bay-1") == stations.end());  // a bay is no station
    const json lanes = fleet.to_json(1000, 1000)["lanes"];
    CHECK(lanes["problem"] == "");
    CHECK(lanes["places"].size() > stations.size());
    const auto dock = std::find_if(lanes["places"].begin(), lanes["places"].end(),
                                   [](const json& place) { return place["name"] == "dock-1"; });
    REQUIRE(dock != lanes["places"].end());
    CHECK(*dock == json{{"name", "dock-1"}, {"kind", "station"}, {"x", 4.25}, {"y", 0.35}});
}

TEST_CASE("fleet view: a lanes file the panel cannot read is said, and any station goes", "[fleet]") {
    FleetView fleet;
    fleet.on_traffic_status(traffic_status("maps/no-such.lanes.toml"), 1000);
    CHECK(fleet.stations().empty());
    const std::string problem = fleet.to_json(1000, 1000)["lanes"]["problem"];
    CHECK_THAT(problem, Contains("maps/no-such.lanes.toml") && Contains("working directory") &&
                            Contains("type the stations"));
}

TEST_CASE("panel model: the state's fleet is null without one, and every status changes the version", "[fleet]") {
    PanelSettings settings;
    PanelModel model(settings, "control_panel", 42, false);
    CHECK(model.state(1000)["fleet"].is_null());
    const uint64_t before = model.version();
    model.on_traffic_status(traffic_status(), 1000);
    model.on_fleet_estimate("r1", diddy::physical_state_t{}, 1000);
    model.on_dispatcher_status(dispatcher_status(), 1000);
    CHECK(model.version() == before + 3);
    CHECK(model.state(1000)["fleet"]["robots"].size() == 3);
}
