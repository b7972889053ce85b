#pragma once
// The members of every diddy LCM type, written out by hand from lcmtypes/*.lcm. The wire
// tests, the fuzz harness's seeds and bus-fuzzer build their messages from these lists: a
// description of the contract that wire_check_gen.py did not write, so a mistake in the
// generator shows up as a disagreement instead of being copied into the tests.
//
// A visitor has: integer(name, value) for every integer that is not an array's count,
// flag(name, int8_t&) for booleans, real(name, double&), reals(name, double (&)[N]),
// text(name, std::string&), and array(name, count, std::vector<E>&) for a variable array
// and the member that counts it. Members come in declaration order.

#include "diddy/adaptation_event_t.hpp"
#include "diddy/adaptation_rule_status_t.hpp"
#include "diddy/adaptation_status_t.hpp"
#include "diddy/battery_t.hpp"
#include "diddy/channel_refusals_t.hpp"
#include "diddy/command_reply_t.hpp"
#include "diddy/command_t.hpp"
#include "diddy/component_status_t.hpp"
#include "diddy/dataload_t.hpp"
#include "diddy/db_commit_t.hpp"
#include "diddy/dbwriter_status_t.hpp"
#include "diddy/engine_power_t.hpp"
#include "diddy/ground_truth_t.hpp"
#include "diddy/host_reply_t.hpp"
#include "diddy/host_request_t.hpp"
#include "diddy/host_status_t.hpp"
#include "diddy/measurement_t.hpp"
#include "diddy/physical_state_t.hpp"
#include "diddy/power_limit_t.hpp"
#include "diddy/fake_motors_t.hpp"
#include "diddy/hw_status_t.hpp"
#include "diddy/raw_accelerometer_t.hpp"
#include "diddy/raw_magnetometer_t.hpp"
#include "diddy/raw_range_t.hpp"
#include "diddy/route_t.hpp"
#include "diddy/point_t.hpp"
#include "diddy/costmap_t.hpp"
#include "diddy/costmap_run_t.hpp"
#include "diddy/sim_box_t.hpp"
#include "diddy/sim_obstacle_t.hpp"
#include "diddy/sim_world_t.hpp"
#include "diddy/sim_clock_t.hpp"
#include "diddy/traffic_grant_t.hpp"
#include "diddy/traffic_reply_t.hpp"
#include "diddy/traffic_request_t.hpp"
#include "diddy/traffic_robot_t.hpp"
#include "diddy/traffic_status_t.hpp"
#include "diddy/task_event_t.hpp"
#include "diddy/task_reply_t.hpp"
#include "diddy/task_request_t.hpp"
#include "diddy/task_t.hpp"
#include "diddy/dispatcher_robot_t.hpp"
#include "diddy/dispatcher_status_t.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <tuple>
#include <vector>

namespace test::wire {

// Every type, as a list for Catch's TEMPLATE_TEST_CASE (which then names each test after its
// type) and as a tuple.
#define DIDDY_LCM_TYPES                                                                              \
    diddy::adaptation_event_t, diddy::adaptation_rule_status_t, diddy::adaptation_status_t,          \
        diddy::battery_t, diddy::channel_refusals_t, diddy::command_reply_t, diddy::command_t,        \
        diddy::component_status_t, diddy::dataload_t, diddy::db_commit_t,         \
        diddy::dbwriter_status_t, diddy::engine_power_t, diddy::ground_truth_t, diddy::host_reply_t, \
        diddy::host_request_t, diddy::host_status_t, diddy::measurement_t, diddy::physical_state_t,  \
        diddy::power_limit_t, diddy::hw_status_t, diddy::fake_motors_t,                              \
        diddy::raw_accelerometer_t, diddy::raw_magnetometer_t, diddy::raw_range_t, diddy::sim_box_t,   \
        diddy::costmap_run_t, diddy::costmap_t, diddy::point_t, diddy::route_t, diddy::sim_clock_t,   \
        diddy::sim_obstacle_t, diddy::sim_world_t, diddy::traffic_grant_t, diddy::traffic_reply_t,     \
        diddy::traffic_request_t, diddy::traffic_robot_t, diddy::traffic_status_t, diddy::task_event_t,  \
        diddy::task_reply_t, diddy::task_request_t, diddy::task_t, diddy::dispatcher_robot_t,   \
        diddy::dispatcher_status_t

using AllTypes = std::tuple<DIDDY_LCM_TYPES>;

template <class V>
void visit_fields(diddy::adaptation_event_t& m, V& v) {
    v.integer("utime", m.utime);
    v.text("rule", m.rule);
    v.text("observed", m.observed);
    v.text("action", m.action);
    v.flag("ok", m.ok);
    v.text("message", m.message);
}

template <class V>
void visit_fields(diddy::adaptation_rule_status_t& m, V& v) {
    v.text("rule", m.rule);
    v.text("state", m.state);
    v.integer("since_utime", m.since_utime);
    v.integer("fired", m.fired);
    v.text("detail", m.detail);
}

template <class V>
void visit_fields(diddy::adaptation_status_t& m, V& v) {
    v.integer("utime", m.utime);
    v.text("instance", m.instance);
    v.text("host", m.host);
    v.text("mode", m.mode);
    v.flag("dry_run", m.dry_run);
    v.flag("busy", m.busy);
    v.text("problem", m.problem);
    v.array("rules", m.n_rules, m.rules);
    v.array("recent", m.n_recent, m.recent);
}

template <class V>
void visit_fields(diddy::power_limit_t& m, V& v) {
    v.integer("utime", m.utime);
    v.text("source", m.source);
    v.real("percent", m.percent);
}

template <class V>
void visit_fields(diddy::hw_status_t& m, V& v) {
    v.integer("utime", m.utime);
    v.text("instance", m.instance);
    v.text("device", m.device);
    v.text("bus", m.bus);
    v.text("addresses", m.addresses);
    v.integer("board_id", m.board_id);
    v.flag("connected", m.connected);
    v.text("last_error", m.last_error);
    v.integer("last_error_utime", m.last_error_utime);
    v.integer("io_errors", m.io_errors);
    v.integer("recoveries", m.recoveries);
    v.integer("board_resets", m.board_resets);
    v.integer("i2c_transactions", m.i2c_transactions);
    v.integer("i2c_bytes", m.i2c_bytes);
    v.flag("failsafe_on", m.failsafe_on);
    v.real("motor1", m.motor1);
    v.real("motor2", m.motor2);
    v.flag("deadman_tripped", m.deadman_tripped);
    v.integer("deadman_trips", m.deadman_trips);
    v.real("battery_volts", m.battery_volts);
    v.text("faults", m.faults);
    v.integer("samples", m.samples);
    v.real("temperature_c", m.temperature_c);
}

template <class V>
void visit_fields(diddy::fake_motors_t& m, V& v) {
    v.integer("utime", m.utime);
    v.text("board", m.board);
    v.real("motor1", m.motor1);
    v.real("motor2", m.motor2);
    v.flag("failsafe_on", m.failsafe_on);
    v.integer("failsafe_trips", m.failsafe_trips);
}

template <class V>
void visit_fields(diddy::battery_t& m, V& v) {
    v.integer("utime", m.utime);
    v.text("source", m.source);
    v.real("volts", m.volts);
}

template <class V>
void visit_fields(diddy::channel_refusals_t& m, V& v) {
    v.text("channel", m.channel);
    v.integer("malformed", m.malformed);
    v.integer("implausible", m.implausible);
    v.text("last", m.last);
}

template <class V>
void visit_fields(diddy::command_reply_t& m, V& v) {
    v.integer("utime", m.utime);
    v.integer("request_id", m.request_id);
    v.text("pathfinder", m.pathfinder);
    v.flag("accepted", m.accepted);
    v.text("message", m.message);
    v.integer("waypoints", m.waypoints);
    v.array("route", m.n_route, m.route);
}

template <class V>
void visit_fields(diddy::command_t& m, V& v) {
    v.integer("utime", m.utime);
    v.integer("action", m.action);
    v.real("x", m.x);
    v.real("y", m.y);
    v.integer("request_id", m.request_id);
}

template <class V>
void visit_fields(diddy::component_status_t& m, V& v) {
    v.text("name", m.name);
    v.text("path", m.path);
    v.text("version", m.version);
    v.integer("state", m.state);
    v.text("error", m.error);
    v.integer("since_utime", m.since_utime);
    v.text("problem", m.problem);
    v.text("warning", m.warning);
    v.array("refused", m.n_refused, m.refused);
    v.flag("isolated", m.isolated);
    v.integer("child_pid", m.child_pid);
    v.integer("restarts", m.restarts);
}

template <class V>
void visit_fields(diddy::dataload_t& m, V& v) {
    v.text("description", m.description);
    v.real("value", m.value);
}

template <class V>
void visit_fields(diddy::db_commit_t& m, V& v) {
    v.integer("utime", m.utime);
    v.integer("last_measurement_id", m.last_measurement_id);
    v.integer("n_measurements", m.n_measurements);
    v.integer("lost_total", m.lost_total);
    v.text("whiteboard_id", m.whiteboard_id);
    v.text("database", m.database);
    v.integer("last_task_event_id", m.last_task_event_id);
}

template <class V>
void visit_fields(diddy::dbwriter_status_t& m, V& v) {
    v.integer("utime", m.utime);
    v.text("name", m.name);
    v.integer("pid", m.pid);
    v.text("database", m.database);
    v.text("whiteboard_id", m.whiteboard_id);
    v.integer("measurements", m.measurements);
    v.real("rate", m.rate);
    v.integer("lost_total", m.lost_total);
    v.integer("dropped", m.dropped);
    v.integer("last_measurement_id", m.last_measurement_id);
    v.integer("last_task_event_id", m.last_task_event_id);
    v.integer("last_commit_utime", m.last_commit_utime);
    v.integer("deleted", m.deleted);
    v.integer("keep_rows", m.keep_rows);
    v.integer("keep_seconds", m.keep_seconds);
    v.flag("stopping", m.stopping);
    v.array("refused", m.n_refused, m.refused);
}

template <class V>
void visit_fields(diddy::engine_power_t& m, V& v) {
    v.integer("utime", m.utime);
    v.integer("left", m.left);
    v.integer("right", m.right);
}

template <class V>
void visit_fields(diddy::ground_truth_t& m, V& v) {
    v.integer("utime", m.utime);
    v.real("x", m.x);
    v.real("y", m.y);
    v.real("bearing_deg", m.bearing_deg);
    v.real("velocity", m.velocity);
    v.real("angular_velocity_dps", m.angular_velocity_dps);
    v.flag("in_contact", m.in_contact);
    v.integer("contacts", m.contacts);
}

template <class V>
void visit_fields(diddy::host_reply_t& m, V& v) {
    v.integer("utime", m.utime);
    v.integer("request_id", m.request_id);
    v.text("host", m.host);
    v.flag("ok", m.ok);
    v.text("message", m.message);
}

template <class V>
void visit_fields(diddy::host_request_t& m, V& v) {
    v.integer("utime", m.utime);
    v.integer("request_id", m.request_id);
    v.text("host", m.host);
    v.text("verb", m.verb);
    v.text("component", m.component);
    v.text("path", m.path);
    v.flag("isolated", m.isolated);
}

template <class V>
void visit_fields(diddy::host_status_t& m, V& v) {
    v.integer("utime", m.utime);
    v.text("host", m.host);
    v.integer("pid", m.pid);
    v.array("components", m.n_components, m.components);
    v.flag("sim_time", m.sim_time);
    v.text("problem", m.problem);
    v.array("refused", m.n_refused, m.refused);
}

template <class V>
void visit_fields(diddy::measurement_t& m, V& v) {
    v.integer("utime", m.utime);
    v.text("sensor", m.sensor);
    v.integer("seq", m.seq);
    v.array("loads", m.n_loads, m.loads);
    v.integer("session", m.session);
    v.flag("sim_time", m.sim_time);
}

template <class V>
void visit_fields(diddy::physical_state_t& m, V& v) {
    v.integer("utime", m.utime);
    v.real("x", m.x);
    v.real("y", m.y);
    v.real("bearing_deg", m.bearing_deg);
    v.real("velocity", m.velocity);
    v.real("acceleration", m.acceleration);
    v.integer("movement_state", m.movement_state);
    v.flag("has_destination", m.has_destination);
    v.real("dest_x", m.dest_x);
    v.real("dest_y", m.dest_y);
    v.text("estimator", m.estimator);
    v.flag("has_uncertainty", m.has_uncertainty);
    v.reals("position_covariance", m.position_covariance);
    v.real("bearing_sd_deg", m.bearing_sd_deg);
    v.real("velocity_sd_mps", m.velocity_sd_mps);
    v.integer("late_samples_used", m.late_samples_used);
    v.integer("late_samples_dropped", m.late_samples_dropped);
    v.integer("arrival_request_id", m.arrival_request_id);
    v.integer("arrival", m.arrival);
    v.text("arrival_problem", m.arrival_problem);
}

template <class V>
void visit_fields(diddy::raw_accelerometer_t& m, V& v) {
    v.integer("utime", m.utime);
    v.text("sensor", m.sensor);
    v.reals("accel_mps2", m.accel_mps2);
}

template <class V>
void visit_fields(diddy::raw_magnetometer_t& m, V& v) {
    v.integer("utime", m.utime);
    v.text("sensor", m.sensor);
    v.reals("field_ut", m.field_ut);
    v.real("temperature_c", m.temperature_c);
}

template <class V>
void visit_fields(diddy::raw_range_t& m, V& v) {
    v.integer("utime", m.utime);
    v.text("board", m.board);
    v.integer("module", m.module);
    v.integer("echo_us", m.echo_us);
    v.flag("filtered", m.filtered);
}

template <class V>
void visit_fields(diddy::point_t& m, V& v) {
    v.real("x", m.x);
    v.real("y", m.y);
}

template <class V>
void visit_fields(diddy::route_t& m, V& v) {
    v.integer("utime", m.utime);
    v.text("pathfinder", m.pathfinder);
    v.integer("request_id", m.request_id);
    v.integer("state", m.state);
    v.text("message", m.message);
    v.array("points", m.n_points, m.points);
}

template <class V>
void visit_fields(diddy::costmap_run_t& m, V& v) {
    v.integer("length", m.length);
    v.integer("cost", m.cost);
}

template <class V>
void visit_fields(diddy::costmap_t& m, V& v) {
    v.integer("utime", m.utime);
    v.text("pathfinder", m.pathfinder);
    v.text("map", m.map);
    v.integer("width", m.width);
    v.integer("height", m.height);
    v.real("resolution", m.resolution);
    v.real("origin_x", m.origin_x);
    v.real("origin_y", m.origin_y);
    v.array("runs", m.n_runs, m.runs);
    v.integer("n_sensed", m.n_sensed);
}

template <class V>
void visit_fields(diddy::sim_box_t& m, V& v) {
    v.text("name", m.name);
    v.real("x_min", m.x_min);
    v.real("y_min", m.y_min);
    v.real("x_max", m.x_max);
    v.real("y_max", m.y_max);
}

template <class V>
void visit_fields(diddy::sim_obstacle_t& m, V& v) {
    v.integer("utime", m.utime);
    v.integer("request_id", m.request_id);
    v.integer("action", m.action);
    v.text("name", m.name);
    v.real("x_min", m.x_min);
    v.real("y_min", m.y_min);
    v.real("x_max", m.x_max);
    v.real("y_max", m.y_max);
}

template <class V>
void visit_fields(diddy::sim_world_t& m, V& v) {
    v.integer("utime", m.utime);
    v.text("map", m.map);
    v.integer("request_id", m.request_id);
    v.flag("accepted", m.accepted);
    v.text("message", m.message);
    v.array("obstacles", m.n_obstacles, m.obstacles);
}

template <class V>
void visit_fields(diddy::traffic_grant_t& m, V& v) {
    v.integer("utime", m.utime);
    v.text("traffic", m.traffic);
    v.integer("move_id", m.move_id);
    v.integer("grant_id", m.grant_id);
    v.flag("to_goal", m.to_goal);
    v.array("points", m.n_points, m.points);
}

template <class V>
void visit_fields(diddy::traffic_request_t& m, V& v) {
    v.integer("utime", m.utime);
    v.integer("request_id", m.request_id);
    v.text("robot", m.robot);
    v.integer("action", m.action);
    v.text("place", m.place);
    v.real("x", m.x);
    v.real("y", m.y);
}

template <class V>
void visit_fields(diddy::traffic_reply_t& m, V& v) {
    v.integer("utime", m.utime);
    v.integer("request_id", m.request_id);
    v.text("traffic", m.traffic);
    v.text("robot", m.robot);
    v.flag("accepted", m.accepted);
    v.text("message", m.message);
    v.text("goal", m.goal);
    v.real("route_m", m.route_m);
}

template <class V>
void visit_fields(diddy::traffic_robot_t& m, V& v) {
    v.text("name", m.name);
    v.integer("state", m.state);
    v.text("node", m.node);
    v.text("goal", m.goal);
    v.integer("move_id", m.move_id);
    v.text("held_by", m.held_by);
    v.real("held_s", m.held_s);
    v.real("longest_hold_s", m.longest_hold_s);
    v.text("message", m.message);
}

template <class V>
void visit_fields(diddy::traffic_status_t& m, V& v) {
    v.integer("utime", m.utime);
    v.text("traffic", m.traffic);
    v.text("lanes", m.lanes);
    v.integer("deadlock_free_up_to", m.deadlock_free_up_to);
    v.flag("recovering", m.recovering);
    v.integer("moves", m.moves);
    v.integer("arrivals", m.arrivals);
    v.integer("deadlocks", m.deadlocks);
    v.array("robots", m.n_robots, m.robots);
}

template <class V>
void visit_fields(diddy::task_event_t& m, V& v) {
    v.integer("utime", m.utime);
    v.flag("sim_time", m.sim_time);
    v.text("dispatcher", m.dispatcher);
    v.integer("event_id", m.event_id);
    v.integer("task_id", m.task_id);
    v.text("event", m.event);
    v.text("state", m.state);
    v.text("robot", m.robot);
    v.text("detail", m.detail);
    v.real("held_s", m.held_s);
    v.integer("request_id", m.request_id);
    v.text("pickup", m.pickup);
    v.text("dropoff", m.dropoff);
    v.integer("deadline_utime", m.deadline_utime);
}

template <class V>
void visit_fields(diddy::task_request_t& m, V& v) {
    v.integer("utime", m.utime);
    v.integer("request_id", m.request_id);
    v.integer("action", m.action);
    v.text("pickup", m.pickup);
    v.text("dropoff", m.dropoff);
    v.real("deadline_s", m.deadline_s);
    v.integer("task_id", m.task_id);
}

template <class V>
void visit_fields(diddy::task_reply_t& m, V& v) {
    v.integer("utime", m.utime);
    v.integer("request_id", m.request_id);
    v.text("dispatcher", m.dispatcher);
    v.flag("accepted", m.accepted);
    v.integer("task_id", m.task_id);
    v.text("message", m.message);
}

template <class V>
void visit_fields(diddy::task_t& m, V& v) {
    v.integer("id", m.id);
    v.text("state", m.state);
    v.text("robot", m.robot);
    v.text("pickup", m.pickup);
    v.text("dropoff", m.dropoff);
    v.integer("submitted_utime", m.submitted_utime);
    v.integer("deadline_utime", m.deadline_utime);
    v.integer("updated_utime", m.updated_utime);
    v.real("held_s", m.held_s);
    v.flag("late", m.late);
    v.text("detail", m.detail);
}

template <class V>
void visit_fields(diddy::dispatcher_robot_t& m, V& v) {
    v.text("name", m.name);
    v.real("volts", m.volts);
    v.flag("charging", m.charging);
    v.text("charger", m.charger);
    v.integer("tasks", m.tasks);
    v.text("detail", m.detail);
}

template <class V>
void visit_fields(diddy::dispatcher_status_t& m, V& v) {
    v.integer("utime", m.utime);
    v.text("dispatcher", m.dispatcher);
    v.flag("ready", m.ready);
    v.text("message", m.message);
    v.text("whiteboard", m.whiteboard);
    v.integer("stored_event_id", m.stored_event_id);
    v.integer("unstored_events", m.unstored_events);
    v.integer("submitted", m.submitted);
    v.integer("delivered", m.delivered);
    v.integer("late", m.late);
    v.integer("cancelled", m.cancelled);
    v.array("tasks", m.n_tasks, m.tasks);
    v.array("robots", m.n_robots, m.robots);
}

template <class V>
void visit_fields(diddy::sim_clock_t& m, V& v) {
    v.integer("utime", m.utime);
    v.real("rate", m.rate);
    v.text("sender", m.sender);
}

// A visitor that passes over every field and into every array's elements: derive from it
// (FieldVisitor<YourVisitor>) and define only the member functions that matter to you.
template <class Derived>
class FieldVisitor {
public:
    template <class Int>
    void integer(const char*, Int&) {}
    void flag(const char*, std::int8_t&) {}
    void real(const char*, double&) {}
    template <std::size_t N>
    void reals(const char* name, double (&values)[N]) {
        for (double& value : values) {
            static_cast<Derived&>(*this).real(name, value);
        }
    }
    void text(const char*, std::string&) {}
    template <class Count, class Element>
    void array(const char*, Count&, std::vector<Element>& elements) {
        for (Element& element : elements) {
            visit_fields(element, static_cast<Derived&>(*this));
        }
    }
};

// Calls f(T{}) once for every type of AllTypes.
template <class F>
void for_each_type(F&& f) {
    std::apply([&](auto... none) { (f(none), ...); }, AllTypes{});
}

}  // namespace test::wire
