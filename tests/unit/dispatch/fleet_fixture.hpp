#pragma once
// The dispatcher's logic on a ring of lanes with three stations, driven by a fake fleet whose
// robots reach a move's place on the next tick, and a fake writer that stores what it is told to.
#include "dispatcher.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <set>

using namespace diddy::dispatch;

namespace dispatch_fixture {

constexpr int64_t kTick = 200'000;

// A 4 m ring, anticlockwise: stations a (south), b (east), c (north), a parking bay west, and
// two chargers: plug-1 east, above b, and plug-2 north, beyond c.
inline std::shared_ptr<const diddy::traffic::LaneGraph> ring() {
    diddy::traffic::LaneDrawing drawing;
    drawing.source = "ring";
    drawing.lanes = {{"south", {{0.0, 0.0}, {4.0, 0.0}}},
                     {"east", {{4.0, 0.0}, {4.0, 4.0}}},
                     {"north", {{4.0, 4.0}, {0.0, 4.0}}},
                     {"west", {{0.0, 4.0}, {0.0, 0.0}}}};
    drawing.places = {{"a", "station", 2.0, 0.0}, {"b", "station", 4.0, 2.0}, {"c", "station", 2.0, 4.0},
                      {"bay", "parking", 0.0, 2.0}, {"plug-1", "charger", 4.0, 3.0},
                      {"plug-2", "charger", 1.0, 4.0}};
    return std::make_shared<diddy::traffic::LaneGraph>(diddy::traffic::build_lane_graph(drawing));
}

inline DispatcherSettings quick() {
    DispatcherSettings settings;
    settings.speed_mps = 0.5;
    settings.loading_us = 1'000'000;
    settings.unloading_us = 1'000'000;
    return settings;
}

// The writer's projection of the events (as diddy-dbwriter keeps table task), for a restart.
struct FakeWhiteboard {
    std::map<int64_t, Task> tasks;
    std::set<int64_t> events;
    int64_t last_event_id = 0;

    void store(const TaskEvent& event) {
        if (events.count(event.event_id)) return;  // a resend
        if (event.previous_event_id > 0 && !events.count(event.previous_event_id)) return;  // in order only
        events.insert(event.event_id);
        last_event_id = std::max(last_event_id, event.event_id);
        Task& task = tasks[event.task_id];
        if (event.event == "submitted") {
            task.id = event.task_id;
            task.request_id = event.request_id;
            task.pickup = event.pickup;
            task.dropoff = event.dropoff;
            task.deadline_utime = event.deadline_utime;
            task.submitted_utime = event.utime;
        }
        task.state = *state_from_name(event.state);
        task.robot = event.robot;
        task.detail = event.detail;
        task.updated_utime = event.utime;
        task.held_s += event.held_s;
        task.last_event_id = event.event_id;
    }

    RecoveredTasks read() const {
        RecoveredTasks stored;
        for (const auto& [id, task] : tasks) {
            (is_finished(task.state) ? stored.finished : stored.open).push_back(task);
            stored.task_of_request[task.request_id] = id;
            stored.last_task_id = std::max(stored.last_task_id, id);
            ++stored.counts.submitted;
        }
        stored.last_event_id = last_event_id;
        return stored;
    }
};

struct Fleet {
    Dispatcher dispatcher{quick()};
    FakeWhiteboard whiteboard;
    std::map<std::string, FleetRobot> robots;
    std::vector<TaskEvent> events;       // every event sent, resends included
    std::vector<MoveOrder> moves;
    std::vector<TaskAnswer> answers;
    bool writer_running = true;
    std::function<bool(const TaskEvent&)> lose;  // the first event it is true of never reaches the writer
    bool robots_drive = true;
    bool traffic_answers = true;  // accepts every move and cancel it is sent
    int64_t now = 0;

    Fleet(std::initializer_list<std::pair<const char*, const char*>> at) {
        dispatcher.use_lanes(ring());
        dispatcher.recover({}, 0, now);
        for (const auto& [name, node] : at) robots[name] = {name, FleetRobot::State::idle, node, 0.0};
        report();
    }

    void report() {
        std::vector<FleetRobot> list;
        for (const auto& [name, robot] : robots) list.push_back(robot);
        dispatcher.fleet(list, now);
    }

    void collect() {
        Outbox out = dispatcher.take_outbox();
        for (const TaskEvent& event : out.events) {
            events.push_back(event);
            if (lose && lose(event)) {
                lose = nullptr;
                continue;
            }
            if (writer_running) whiteboard.store(event);
        }
        for (const MoveOrder& move : out.moves) {
            moves.push_back(move);
            if (traffic_answers) dispatcher.move_accepted(move.robot, move.move_id);
            if (robots_drive && !move.cancel) {  // there by the next tick
                robots[move.robot].node = move.place;
                dispatcher.arrival(move.robot, move.move_id, true, "", now);
            }
        }
        answers.insert(answers.end(), out.answers.begin(), out.answers.end());
        if (writer_running) dispatcher.stored(whiteboard.last_event_id);
        collect_answers();
    }

    void collect_answers() {
        Outbox out = dispatcher.take_outbox();
        answers.insert(answers.end(), out.answers.begin(), out.answers.end());
        events.insert(events.end(), out.events.begin(), out.events.end());
    }

    void add(int64_t request, const std::string& pickup, const std::string& dropoff, double deadline_s = 0.0) {
        dispatcher.add(request, pickup, dropoff, deadline_s, now);
        collect();
    }

    void run(double seconds) {
        for (int64_t end = now + static_cast<int64_t>(seconds * 1e6); now < end; now += kTick) {
            report();
            dispatcher.tick(now);
            collect();
        }
    }

    // The events of one task, in order, resends left out.
    std::vector<std::string> steps(int64_t task_id) const {
        std::vector<std::string> names;
        int64_t last = 0;
        for (const TaskEvent& event : events) {
            if (event.task_id != task_id || event.event_id <= last) continue;
            last = event.event_id;
            names.push_back(event.event);
        }
        return names;
    }

    // A copy (id 0 when there is none such).
    Task task(int64_t id) const {
        for (const Task& task : dispatcher.tasks()) {
            if (task.id == id) return task;
        }
        return {};
    }
};

inline const std::vector<std::string> kDelivery{"submitted",  "assigned",  "to_pickup", "loading",
                                         "to_dropoff", "unloading", "delivered"};

}  // namespace dispatch_fixture

using namespace dispatch_fixture;
