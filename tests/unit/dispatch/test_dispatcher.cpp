// The dispatcher's logic: assignment, the write-ahead of every step, failures, cancels and a
// restart, on the ring of fleet_fixture.hpp.
#include "fleet_fixture.hpp"

#include <catch2/catch.hpp>

using Catch::Matchers::Contains;

TEST_CASE("a task goes through every step to delivery, each stored before the next", "[dispatch]") {
    Fleet fleet({{"r1", "bay"}});
    fleet.add(7, "a", "b");
    REQUIRE(fleet.answers.size() == 1);
    CHECK(fleet.answers[0].accepted);
    CHECK(fleet.answers[0].task_id == 1);
    CHECK_THAT(fleet.answers[0].message, Contains("task 1 added: a to b"));
    fleet.run(10);
    CHECK(fleet.steps(1) == kDelivery);
    REQUIRE(fleet.moves.size() == 2);
    CHECK(fleet.moves[0].place == "a");
    CHECK(fleet.moves[1].place == "b");
    // Each says how long the robot stands there, so that traffic does not send it away meanwhile.
    CHECK(fleet.moves[0].stay_ms == quick().loading_us / 1000);
    CHECK(fleet.moves[1].stay_ms == quick().unloading_us / 1000);
    CHECK(fleet.moves[0].stay_ms > 0);
    CHECK(fleet.dispatcher.counts().delivered == 1);
    CHECK(fleet.task(1).state == TaskState::delivered);
}

TEST_CASE("an add is answered only once stored, and a resend is one task", "[dispatch]") {
    Fleet fleet({{"r1", "bay"}});
    fleet.writer_running = false;
    fleet.add(7, "a", "b");
    CHECK(fleet.answers.empty());
    fleet.run(2);
    // Decided, but not acted on: no robot moves for a task the whiteboard does not hold.
    CHECK(fleet.steps(1) == std::vector<std::string>{"submitted", "assigned", "to_pickup"});
    CHECK(fleet.moves.empty());
    CHECK(std::count_if(fleet.events.begin(), fleet.events.end(), [](const TaskEvent& e) { return e.task_id == 1; }) >= 3);
    fleet.add(7, "a", "b");  // the client's resend
    CHECK(fleet.answers.empty());
    fleet.writer_running = true;
    fleet.run(0.6);  // the next resend is stored
    REQUIRE(fleet.answers.size() == 1);
    CHECK(fleet.answers[0].task_id == 1);
    fleet.add(7, "a", "b");
    REQUIRE(fleet.answers.size() == 2);
    CHECK(fleet.answers[1].task_id == 1);
    CHECK(fleet.dispatcher.counts().submitted == 1);
}

TEST_CASE("an event lost on the way holds back every step after it until it is sent again", "[dispatch]") {
    Fleet fleet({{"r1", "bay"}, {"r2", "c"}});
    fleet.lose = [](const TaskEvent& event) { return event.event == "assigned"; };
    fleet.add(1, "a", "b");
    fleet.add(2, "c", "a");
    fleet.run(0.4);
    // Task 1's assignment was lost; nothing sent after it is stored before it is, so neither robot moves.
    CHECK(fleet.task(1).state == TaskState::to_pickup);
    CHECK(fleet.task(2).state == TaskState::to_pickup);
    CHECK(fleet.dispatcher.unstored_events() == 4);
    CHECK(fleet.moves.empty());
    fleet.run(0.6);  // the resend comes
    CHECK(fleet.dispatcher.unstored_events() <= 1);
    fleet.run(20);
    CHECK(fleet.steps(1) == kDelivery);
    CHECK(fleet.steps(2) == kDelivery);
    for (const auto& [id, task] : fleet.whiteboard.tasks) CHECK(task.state == TaskState::delivered);
}

TEST_CASE("a task naming no station is refused with the stations", "[dispatch]") {
    Fleet fleet({{"r1", "bay"}});
    fleet.add(1, "nowhere", "b");
    fleet.add(2, "bay", "b");
    fleet.add(3, "a", "a");
    fleet.add(4, "a", "b", -5.0);
    REQUIRE(fleet.answers.size() == 4);
    for (const TaskAnswer& answer : fleet.answers) CHECK_FALSE(answer.accepted);
    CHECK_THAT(fleet.answers[0].message, Contains("\"nowhere\" is no place of the lane graph ring; its "
                                                           "stations are a, b, c"));
    CHECK_THAT(fleet.answers[1].message, Contains("\"bay\" is a parking place, not a station"));
    CHECK_THAT(fleet.answers[2].message, Contains("both a"));
    CHECK_THAT(fleet.answers[3].message, Contains("deadline -5 s"));
    CHECK(fleet.events.empty());
}

TEST_CASE("a task goes to the robot that delivers it first", "[dispatch]") {
    Fleet fleet({{"far", "c"}, {"near", "a"}});
    fleet.add(1, "a", "b");
    fleet.run(0.4);
    CHECK(fleet.task(1).robot == "near");
    // With a task in its queue, the same robot is slower than the other for the next one.
    fleet.robots_drive = false;
    fleet.add(2, "a", "c");
    fleet.add(3, "a", "c");
    fleet.run(0.4);
    CHECK(fleet.task(2).robot != fleet.task(3).robot);
}

TEST_CASE("a robot takes at most queue_depth tasks; the rest wait for room", "[dispatch]") {
    Fleet fleet({{"r1", "bay"}});
    for (int request = 1; request <= 3; ++request) fleet.add(request, "a", "b");
    fleet.run(0.4);
    CHECK(fleet.task(1).robot == "r1");
    CHECK(fleet.task(2).state == TaskState::assigned);
    CHECK(fleet.task(3).state == TaskState::queued);
    fleet.run(30);
    for (int64_t id = 1; id <= 3; ++id) CHECK(fleet.steps(id) == kDelivery);
}

TEST_CASE("a failed robot's unloaded tasks go to another; a carried one waits for it", "[dispatch]") {
    Fleet fleet({{"r1", "a"}, {"r2", "c"}});
    fleet.robots_drive = false;
    fleet.add(1, "a", "b");  // r1 is at a: it loads at once
    fleet.add(2, "c", "a");  // r2's
    fleet.run(0.6);
    REQUIRE(fleet.task(1).robot == "r1");
    REQUIRE(fleet.task(2).robot == "r2");
    fleet.dispatcher.arrival("r1", fleet.moves[0].move_id, true, "", fleet.now);
    fleet.run(0.4);
    REQUIRE(fleet.task(1).state == TaskState::loading);
    fleet.robots["r1"].state = FleetRobot::State::failed;
    fleet.robots["r2"].state = FleetRobot::State::failed;
    fleet.robots["r3"] = {"r3", FleetRobot::State::idle, "bay", 0.0};
    fleet.robots_drive = true;
    fleet.run(1);
    CHECK(fleet.task(1).state == TaskState::stranded);
    CHECK_THAT(fleet.task(1).detail, Contains("r1 failed with the load"));
    CHECK(fleet.task(2).robot == "r3");  // given back, and given again
    fleet.run(20);
    CHECK(fleet.steps(2) == std::vector<std::string>{"submitted", "assigned", "to_pickup", "unassigned", "assigned",
                                                     "to_pickup", "loading", "to_dropoff", "unloading", "delivered"});
    CHECK(fleet.task(1).state == TaskState::stranded);
    fleet.robots["r1"].state = FleetRobot::State::idle;  // it answers again
    fleet.run(10);
    CHECK(fleet.steps(1) == std::vector<std::string>{"submitted", "assigned", "to_pickup", "loading", "stranded",
                                                     "to_dropoff", "unloading", "delivered"});
}

TEST_CASE("a dispatcher started again goes on from the last stored step, repeating none", "[dispatch]") {
    Fleet fleet({{"r1", "bay"}});
    fleet.robots_drive = false;
    fleet.add(1, "a", "b");
    fleet.run(0.6);
    REQUIRE(fleet.moves.size() == 1);
    fleet.dispatcher.arrival("r1", fleet.moves[0].move_id, true, "", fleet.now);
    fleet.robots["r1"].node = "a";
    fleet.run(2);  // loaded, and on its way to b
    REQUIRE(fleet.task(1).state == TaskState::to_dropoff);
    REQUIRE(fleet.moves.size() == 2);
    const int64_t leg = fleet.moves[1].move_id;
    // The robot arrives at b while the dispatcher is away; its pathfinder claims the move's id.
    Dispatcher again(quick());
    again.use_lanes(ring());
    again.recover(fleet.whiteboard.read(), 100, fleet.now);
    again.fleet({{"r1", FleetRobot::State::idle, "b", 0.0}}, fleet.now);
    again.arrival("r1", leg, true, "", fleet.now);
    again.tick(fleet.now);
    Outbox first = again.take_outbox();
    REQUIRE(first.moves.size() == 1);
    CHECK(first.moves[0].move_id == leg);  // the same move asked again, not a new leg
    CHECK(first.moves[0].place == "b");
    std::vector<std::string> steps;
    for (int i = 0; i < 20; ++i) {
        fleet.now += kTick;
        again.tick(fleet.now);
        for (const TaskEvent& event : again.take_outbox().events) {
            if (event.event_id > 100 && std::find(steps.begin(), steps.end(), event.event) == steps.end()) {
                steps.push_back(event.event);
            }
            fleet.whiteboard.store(event);
        }
        again.stored(fleet.whiteboard.last_event_id);
    }
    CHECK(steps == std::vector<std::string>{"unloading", "delivered"});
    CHECK(again.counts().delivered == 1);
}

TEST_CASE("a robot that failed while the dispatcher was away gives its tasks back when they are read", "[dispatch]") {
    Fleet fleet({{"r1", "bay"}, {"r2", "c"}});
    fleet.robots_drive = false;
    fleet.add(1, "a", "b");
    fleet.run(0.6);
    const std::string first = fleet.task(1).robot;
    REQUIRE(fleet.task(1).state == TaskState::to_pickup);
    Dispatcher again(quick());
    again.use_lanes(ring());
    // Traffic reports the robot failed before the whiteboard is read.
    again.fleet({{first, FleetRobot::State::failed, "bay", 0.0}, {first == "r1" ? "r2" : "r1", FleetRobot::State::idle, "c", 0.0}},
                fleet.now);
    again.recover(fleet.whiteboard.read(), 100, fleet.now);
    const Outbox out = again.take_outbox();
    REQUIRE(out.events.size() == 1);
    CHECK(out.events[0].event == "unassigned");
    CHECK(out.events[0].task_id == 1);
}

TEST_CASE("a cancelled task stops its robot, and says where a load stays", "[dispatch]") {
    Fleet fleet({{"r1", "bay"}});
    fleet.robots_drive = false;
    fleet.add(1, "a", "b");
    fleet.add(2, "a", "c");
    fleet.add(3, "b", "c");
    fleet.run(0.6);
    fleet.dispatcher.cancel(10, 3, fleet.now);  // still queued
    fleet.collect();
    fleet.dispatcher.cancel(11, 1, fleet.now);  // driving to its pickup
    fleet.collect();
    REQUIRE(fleet.answers.size() == 5);
    CHECK(fleet.answers[3].accepted);
    CHECK(fleet.answers[4].accepted);
    // The cancel is a request of its own: traffic answers a resent id without doing anything.
    const auto cancel = std::find_if(fleet.moves.begin(), fleet.moves.end(), [](const MoveOrder& m) { return m.cancel; });
    REQUIRE(cancel != fleet.moves.end());
    CHECK(cancel->robot == "r1");
    CHECK(cancel->move_id != fleet.moves.front().move_id);
    fleet.dispatcher.cancel(12, 1, fleet.now);
    fleet.collect();
    CHECK_FALSE(fleet.answers.back().accepted);
    CHECK_THAT(fleet.answers.back().message, Contains("task 1 is cancelled already"));
    fleet.dispatcher.cancel(13, 99, fleet.now);
    fleet.collect();
    CHECK_THAT(fleet.answers.back().message, Contains("no open task 99"));
    // Task 2 comes next; cancelled while loading, its load stays on the robot.
    fleet.robots_drive = true;
    fleet.run(1.0);
    const auto loading = [&] { return fleet.task(2).state == TaskState::loading; };
    for (int i = 0; i < 20 && !loading(); ++i) fleet.run(0.2);
    REQUIRE(loading());
    fleet.dispatcher.cancel(14, 2, fleet.now);
    fleet.collect();
    CHECK_THAT(fleet.answers.back().message, Contains("with its load on r1"));
    CHECK(fleet.dispatcher.counts().cancelled == 3);
}

TEST_CASE("a cancel traffic has not answered is sent again until it is, and not after a new move", "[dispatch]") {
    Fleet fleet({{"r1", "bay"}});
    fleet.robots_drive = false;
    fleet.add(1, "a", "b");
    fleet.run(0.6);
    fleet.traffic_answers = false;  // the CANCEL, or traffic's answer to it, is lost on the bus
    fleet.dispatcher.cancel(10, 1, fleet.now);
    fleet.collect();
    const auto cancels = [&] {
        std::vector<int64_t> ids;
        for (const MoveOrder& move : fleet.moves) {
            if (move.cancel) ids.push_back(move.move_id);
        }
        return ids;
    };
    REQUIRE(cancels().size() == 1);
    fleet.run(3.5 * static_cast<double>(quick().retry_us) / 1e6);
    const auto resent = cancels();
    REQUIRE(resent.size() >= 3);
    CHECK(std::all_of(resent.begin(), resent.end(), [&](int64_t id) { return id == resent.front(); }));
    // Answered: no more copies.
    fleet.dispatcher.move_accepted("r1", resent.front());
    fleet.run(3.0 * static_cast<double>(quick().retry_us) / 1e6);
    CHECK(cancels().size() == resent.size());

    // Unanswered again, and the robot's next task sends it on a new move: a late copy of the
    // CANCEL would stop that move, so none goes after it.
    fleet.add(2, "b", "c");
    fleet.run(0.6);
    fleet.dispatcher.cancel(11, 2, fleet.now);
    fleet.collect();
    fleet.traffic_answers = true;
    fleet.add(3, "c", "a");
    fleet.run(0.6);
    const auto move_3 = std::find_if(fleet.moves.rbegin(), fleet.moves.rend(), [](const MoveOrder& m) { return !m.cancel; });
    REQUIRE(move_3 != fleet.moves.rend());
    CHECK(move_3->place == "c");
    fleet.traffic_answers = false;
    const std::size_t sent = fleet.moves.size();
    fleet.run(3.0 * static_cast<double>(quick().retry_us) / 1e6);
    for (std::size_t i = sent; i < fleet.moves.size(); ++i) CHECK_FALSE(fleet.moves[i].cancel);
}

TEST_CASE("a deadline no robot can meet is refused; one missed is counted late", "[dispatch]") {
    Fleet fleet({{"r1", "c"}});
    fleet.add(1, "a", "b", 3.0);  // c to a alone is 8 m at 0.5 m/s
    REQUIRE(fleet.answers.size() == 1);
    CHECK_FALSE(fleet.answers[0].accepted);
    CHECK_THAT(fleet.answers[0].message, Contains("the quickest robot (r1 at c) needs about"));
    fleet.robots_drive = false;
    fleet.add(2, "a", "b", 60.0);  // task 1: a refused add is no task
    REQUIRE(fleet.answers.back().task_id == 1);
    fleet.run(0.6);
    REQUIRE_FALSE(fleet.moves.empty());
    fleet.run(61);  // it never gets there in time
    fleet.robots_drive = true;
    fleet.dispatcher.arrival("r1", fleet.moves.back().move_id, true, "", fleet.now);
    fleet.run(10);
    CHECK(fleet.steps(1).back() == "delivered");
    CHECK_THAT(fleet.task(1).detail, Contains("after its deadline"));
    CHECK(fleet.dispatcher.counts().late == 1);
}

TEST_CASE("a move traffic refuses, or a robot left idle short of its station, is asked again", "[dispatch]") {
    Fleet fleet({{"r1", "bay"}});
    fleet.robots_drive = false;
    fleet.add(1, "a", "b");
    fleet.run(0.6);
    REQUIRE(fleet.moves.size() == 1);
    fleet.dispatcher.move_refused("r1", fleet.moves[0].move_id, "r1 is off the lanes", fleet.now);
    CHECK_THAT(fleet.task(1).detail, Contains("traffic refused its move: r1 is off the lanes"));
    fleet.run(2.0);
    CHECK(fleet.moves.size() == 1);  // not before retry_ms
    fleet.run(1.4);
    REQUIRE(fleet.moves.size() == 2);
    CHECK(fleet.moves[1].move_id != fleet.moves[0].move_id);  // a resend of the old id would get the old answer
    fleet.run(3.4);  // idle all along, no arrival: asked again
    CHECK(fleet.moves.size() == 3);
    // Refused again and again, it asks less and less often: after 3, 6, 12 s.
    for (int refusal = 0; refusal < 3; ++refusal) {
        fleet.dispatcher.move_refused("r1", fleet.moves.back().move_id, "shelf is where r9 stopped", fleet.now);
        const std::size_t before = fleet.moves.size();
        fleet.run(3.0 * (1 << (refusal + 1)) - 0.4);
        CHECK(fleet.moves.size() == before);
        fleet.run(0.8);
        CHECK(fleet.moves.size() == before + 1);
    }
}

TEST_CASE("a move traffic has not answered is sent again with its id; an accepted one that ends short, anew",
          "[dispatch]") {
    Fleet fleet({{"r1", "bay"}});
    fleet.robots_drive = false;
    fleet.traffic_answers = false;  // in lockstep the robot's time runs on while traffic's answer travels
    fleet.add(1, "a", "b");
    fleet.run(0.6);
    REQUIRE(fleet.moves.size() == 1);
    const int64_t first = fleet.moves[0].move_id;
    fleet.run(3.4);  // the robot still reported idle: not a move given up, one not heard yet
    REQUIRE(fleet.moves.size() == 2);
    CHECK(fleet.moves[1].move_id == first);
    fleet.dispatcher.move_accepted("r1", first);
    fleet.run(2.0);
    CHECK(fleet.moves.size() == 2);  // accepted: the idle reports before it do not count
    fleet.run(1.4);  // idle since it was accepted, for retry_ms: traffic finished or dropped it
    REQUIRE(fleet.moves.size() == 3);
    CHECK(fleet.moves[2].move_id != first);
}

TEST_CASE("a robot's holds at stop lines are added to its task", "[dispatch]") {
    Fleet fleet({{"r1", "bay"}});
    fleet.robots_drive = false;
    fleet.add(1, "a", "b");
    fleet.run(0.6);
    fleet.robots["r1"].state = FleetRobot::State::held;
    for (double held = 0.2; held <= 2.0; held += 0.2) {
        fleet.robots["r1"].held_s = held;
        fleet.run(0.2);
    }
    fleet.robots["r1"].state = FleetRobot::State::moving;
    fleet.robots["r1"].held_s = 0.0;
    fleet.run(0.2);
    fleet.dispatcher.arrival("r1", fleet.moves.back().move_id, true, "", fleet.now);
    fleet.run(0.4);
    CHECK(fleet.task(1).state == TaskState::loading);
    CHECK(fleet.task(1).held_s > 1.9);
    CHECK(fleet.task(1).held_s < 2.1);
}
