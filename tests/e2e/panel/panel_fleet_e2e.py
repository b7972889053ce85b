#!/usr/bin/env python3
"""The control panel's fleet view in a real browser, against a fleet this script plays.

Run by tests/e2e/control_panel_fleet.sh, which starts host "panel" (only a panel, on loopback)
and writes the lane graph --lanes (stations dock-1 and shelf-1, charger bay-1). This script
publishes what traffic, a dispatcher and two robots would (DIDDY_TRAFFIC_STATUS,
DIDDY_DISPATCHER_STATUS, DIDDY_PHYSICAL_STATE/NAME, DIDDY_GROUND_TRUTH/NAME, DIDDY_ROUTE/NAME)
and answers DIDDY_TASK_REQUEST as a dispatcher, but only each request's second copy, so that
the panel must send again with the same id. Debian's chromium, headless, through the page's
hooks of docs/control-panel.md:

  1. before any fleet, #fleet is hidden and no robot is drawn;
  2. the robots on the arena at their estimates and true poses, with their names and traffic
     states (r2 held by r1); r1's planned route, r2's dashed line to its goal; the lane
     graph's places; #fleet-robots with each robot's state, task and battery (r2 charging at
     bay-1); #task-table with every task and the counts;
  3. a click on r1's marker filters the table to r1's tasks and highlights it, and sets no
     destination; a click on r2's row filters to r2, the same row again clears it; "all" too;
  4. #task-form offers the lane graph's stations, adds a task: the dispatcher's reply shows
     (#message ok), after the panel sent the request twice with one id; the new task is listed;
     a station not in the lane graph is refused by the panel, with the stations;
  5. Cancel on an open task: the dispatcher's answer shows;
  6. no dispatcher answering: #message says what to start (docs/tasks.md);
  7. no JavaScript error in the console; screenshots in --work.
"""

import sys
import threading
import time

import lcm
from diddy.dispatcher_robot_t import dispatcher_robot_t
from diddy.dispatcher_status_t import dispatcher_status_t
from diddy.ground_truth_t import ground_truth_t
from diddy.physical_state_t import physical_state_t
from diddy.route_t import route_t
from diddy.task_reply_t import task_reply_t
from diddy.task_request_t import task_request_t
from diddy.task_t import task_t
from diddy.traffic_robot_t import traffic_robot_t
from diddy.traffic_status_t import traffic_status_t
from panel_browser import screenshot
from panel_e2e import browser_test_main, check, check_console, ok, open_panel, text, wait_message, wait_until
from panel_world_e2e import planned_route


def utime():
    return int(time.time() * 1e6)


def make_task(id, state, robot, pickup, dropoff, deadline_s=0, late=False, detail=""):
    t = task_t()
    t.id, t.state, t.robot, t.pickup, t.dropoff = id, state, robot, pickup, dropoff
    t.submitted_utime = t.updated_utime = utime()
    t.deadline_utime = utime() + int(deadline_s * 1e6) if deadline_s else 0
    t.held_s, t.late, t.detail = 0.0, late, detail
    return t


class FakeFleet:
    """Traffic, a dispatcher and two robots on the bus, five times a second; and the
    dispatcher's answers to task requests, the second copy of each."""

    def __init__(self, lanes):
        self.bus = lcm.LCM()
        self.lanes = lanes
        self.lock = threading.Lock()
        self.publishing = False
        self.answering = True
        self.copies = {}      # request_id: how many copies heard
        self.requests = []    # the requests answered
        self.tasks = [make_task(1, "to_pickup", "r1", "dock-1", "shelf-1", deadline_s=600),
                      make_task(2, "assigned", "r1", "shelf-1", "dock-1"),
                      make_task(3, "to_dropoff", "r2", "dock-1", "shelf-1", late=True, detail="carrying"),
                      make_task(4, "queued", "", "shelf-1", "dock-1"),
                      make_task(5, "delivered", "r2", "dock-1", "shelf-1", detail="on time")]
        self.bus.subscribe("DIDDY_TASK_REQUEST", self.on_request)
        self.stopping = False
        self.threads = [threading.Thread(target=self.publish_loop, daemon=True),
                        threading.Thread(target=self.handle_loop, daemon=True)]
        for thread in self.threads:
            thread.start()

    def on_request(self, channel, data):
        request = task_request_t.decode(data)
        with self.lock:
            self.copies[request.request_id] = self.copies.get(request.request_id, 0) + 1
            if not self.answering or self.copies[request.request_id] != 2:
                return
            self.requests.append(request)
            reply = task_reply_t()
            reply.utime, reply.request_id, reply.dispatcher, reply.accepted = utime(), request.request_id, "dispatcher", True
            if request.action == task_request_t.ADD:
                reply.task_id = max(t.id for t in self.tasks) + 1
                self.tasks.insert(0, make_task(reply.task_id, "queued", "", request.pickup, request.dropoff,
                                               deadline_s=request.deadline_s))
                reply.message = f"task {reply.task_id} added: {request.pickup} to {request.dropoff}"
            else:
                reply.task_id = request.task_id
                for t in self.tasks:
                    if t.id == request.task_id:
                        t.state = "cancelled"
                reply.message = f"task {request.task_id} cancelled"
        self.bus.publish("DIDDY_TASK_REPLY", reply.encode())

    def handle_loop(self):
        while not self.stopping:
            self.bus.handle_timeout(100)

    def traffic_status(self):
        s = traffic_status_t()
        s.utime, s.traffic, s.lanes, s.deadlock_free_up_to = utime(), "traffic", self.lanes, 2
        s.recovering, s.moves, s.arrivals, s.deadlocks = False, 3, 1, 0
        rows = []
        for name, state, node, goal, held_by in (("r1", traffic_robot_t.MOVING, "east-1", "shelf-1", ""),
                                                 ("r2", traffic_robot_t.HELD, "back-3", "dock-1", "r1")):
            r = traffic_robot_t()
            r.name, r.state, r.node, r.goal, r.move_id, r.held_by = name, state, node, goal, 7, held_by
            r.held_s, r.longest_hold_s = (1.5, 1.5) if held_by else (0.0, 0.0)
            r.message = f"waits for {held_by}" if held_by else ""
            rows.append(r)
        s.robots, s.n_robots = rows, len(rows)
        return s

    def dispatcher_status(self):
        s = dispatcher_status_t()
        s.utime, s.dispatcher, s.ready, s.message, s.whiteboard = utime(), "dispatcher", True, "", "/tmp/fleet.db"
        s.stored_event_id, s.unstored_events = 12, 0
        with self.lock:
            s.tasks = list(self.tasks)
        s.n_tasks = len(s.tasks)
        s.submitted, s.delivered, s.late = len(s.tasks), sum(t.state == "delivered" for t in s.tasks), 1
        s.cancelled = sum(t.state == "cancelled" for t in s.tasks)
        robots = []
        for name, volts, charging, charger in (("r1", 11.6, False, ""), ("r2", 10.2, True, "bay-1")):
            r = dispatcher_robot_t()
            r.name, r.volts, r.charging, r.charger = name, volts, charging, charger
            r.tasks = sum(t.robot == name and t.state not in ("delivered", "cancelled") for t in s.tasks)
            r.detail = f"charging at {charger}" if charging else ""
            robots.append(r)
        s.robots, s.n_robots = robots, len(robots)
        return s

    def publish_loop(self):
        while not self.stopping:
            if self.publishing:
                self.bus.publish("DIDDY_TRAFFIC_STATUS", self.traffic_status().encode())
                self.bus.publish("DIDDY_DISPATCHER_STATUS", self.dispatcher_status().encode())
                for name, (x, y, bearing), truth in (("r1", (2.0, 1.0, 90.0), (2.03, 1.02)),
                                                     ("r2", (4.0, 2.0, 0.0), (3.98, 2.01))):
                    p = physical_state_t()
                    p.utime, p.x, p.y, p.bearing_deg, p.estimator = utime(), x, y, bearing, "fused"
                    self.bus.publish(f"DIDDY_PHYSICAL_STATE/{name}", p.encode())
                    g = ground_truth_t()
                    g.utime, g.x, g.y, g.bearing_deg = utime(), truth[0], truth[1], bearing
                    self.bus.publish(f"DIDDY_GROUND_TRUTH/{name}", g.encode())
                route = planned_route(route_t.PLANNED, ((2.0, 1.0), (4.0, 1.0), (4.0, 3.0)), "")
                self.bus.publish("DIDDY_ROUTE/r1", route.encode())
            time.sleep(0.2)


def rows(page, selector):
    """The data-task-id (or data-robot) of each row the table shows."""
    return page.eval_on_selector_all(selector, "rs => rs.map(r => r.dataset.taskId || r.dataset.robot)")


def marker_at(page, selector):
    el = page.locator(selector)
    if el.count() != 1:
        return f"{el.count()} of {selector}"
    return {"x": float(el.get_attribute("data-x")), "y": float(el.get_attribute("data-y"))}


def run(browser, args, console, pages, fleet):
    page = open_panel(browser, args.url, console, pages, "panel")

    # 1. No fleet yet: the one-robot panel.
    wait_until("the page has its first state", lambda: text(page, "#panel-info") != "connecting…" or "connecting", 20)
    check(page.locator("#fleet").is_hidden(), "#fleet is shown with no fleet on the bus")
    check(page.locator(".fleet-robot").count() == 0, "robots are drawn with no fleet on the bus")
    ok("no fleet on the bus: #fleet hidden, no fleet robot drawn")

    # 2. The fleet drawn.
    fleet.publishing = True
    wait_until("#fleet is shown", lambda: page.locator("#fleet").is_visible() or "hidden", 20)
    r1 = wait_until("r1's estimate is drawn", lambda: marker_at(page, '.fleet-robot[data-robot="r1"] .fleet-estimate'), 20)
    check(abs(r1["x"] - 2.0) < 1e-6 and abs(r1["y"] - 1.0) < 1e-6, f"r1's estimate is drawn at {r1}")
    t1 = marker_at(page, '.fleet-robot[data-robot="r1"] .fleet-truth')
    check(isinstance(t1, dict) and abs(t1["x"] - 2.03) < 1e-6, f"r1's true pose is drawn at {t1}")
    r2 = page.locator('.fleet-robot[data-robot="r2"]')
    check(r2.get_attribute("data-state") == "held" and r2.get_attribute("data-held-by") == "r1",
          f"r2 is drawn {r2.get_attribute('data-state')}, held by {r2.get_attribute('data-held-by')!r}")
    check("r2" in (r2.locator(".fleet-name").text_content() or ""), "r2's marker has no name")
    route = page.locator('.fleet-robot[data-robot="r1"] .fleet-route')
    check(route.get_attribute("data-state") == "PLANNED" and route.get_attribute("data-points") == "3",
          f"r1's route: {route.get_attribute('data-state')}, {route.get_attribute('data-points')} points")
    to_goal = page.locator('.fleet-robot[data-robot="r2"] .fleet-route')
    check(to_goal.count() == 1 and to_goal.get_attribute("data-state") == "GOAL",
          "r2, with no planned route, has no line to its goal dock-1")
    check(page.locator('.place[data-name="shelf-1"][data-kind="station"]').count() == 1 and
          page.locator('.place[data-name="bay-1"][data-kind="charger"]').count() == 1,
          "the lane graph's places are not drawn")
    ok("r1 and r2 drawn at their estimates and true poses with their names, r2 held by r1; r1's planned route, "
       "r2's line to its goal; the lane graph's stations and charger")

    robot_row = lambda name: page.locator(f'#fleet-robots tr[data-robot="{name}"]')
    check("held by r1" in text(page, '#fleet-robots tr[data-robot="r2"] .traffic-state'),
          f"r2's traffic cell reads {text(page, '#fleet-robots tr[data-robot=r2] .traffic-state')!r}")
    check("#1 to_pickup" in text(page, '#fleet-robots tr[data-robot="r1"] .current-task'),
          f"r1's task cell reads {text(page, '#fleet-robots tr[data-robot=r1] .current-task')!r}")
    battery = text(page, '#fleet-robots tr[data-robot="r2"] .battery')
    check("10.20 V" in battery and "charging at bay-1" in battery, f"r2's battery reads {battery!r}")
    check(robot_row("r1").count() == 1, "r1 has no row in #fleet-robots")
    all_tasks = wait_until("the task list", lambda: (lambda r: r if len(r) == 5 else str(r))(rows(page, "#task-table tr.task")), 10)
    check(all_tasks == ["1", "2", "3", "4", "5"], f"#task-table lists {all_tasks}")
    check(text(page, '#task-table tr[data-task-id="3"] .deadline') == "late", "task 3 is not shown late")
    check(page.locator('#task-table tr[data-task-id="5"] button.cancel-task').count() == 0,
          "the delivered task 5 has a Cancel button")
    counts = text(page, "#task-counts")
    check(counts.startswith("4 open, 5 submitted, 1 delivered, 1 late"), f"#task-counts reads {counts!r}")
    ok(f"#fleet-robots: r2 held by r1, charging at bay-1, r1 on task 1; #task-table lists 5 tasks; {counts}")
    screenshot(page, f"{args.work}/control-panel-fleet.png")

    # 3. One click filters.
    message_before = text(page, "#message")
    page.locator('.fleet-robot[data-robot="r1"] .fleet-estimate').click()
    wait_until("a click on r1's marker filters to r1's tasks",
               lambda: (lambda r: r if r == ["1", "2"] else str(r))(rows(page, "#task-table tr.task")), 10)
    check(page.get_attribute("#task-filter", "data-robot") == "r1", "#task-filter does not name r1")
    check("selected" in (page.get_attribute('.fleet-robot[data-robot="r1"]', "class") or ""),
          "r1's marker is not highlighted")
    check("selected" in (robot_row("r1").get_attribute("class") or ""), "r1's row is not highlighted")
    time.sleep(0.5)
    check(text(page, "#message") == message_before, f"a click on a robot sent something: {text(page, '#message')!r}")
    ok("a click on r1's marker: the task list shows r1's tasks 1 and 2, r1 highlighted, no destination sent")
    robot_row("r2").click()
    wait_until("a click on r2's row filters to r2's tasks",
               lambda: (lambda r: r if r == ["3", "5"] else str(r))(rows(page, "#task-table tr.task")), 10)
    robot_row("r2").click()
    wait_until("a second click on r2 clears the filter",
               lambda: (lambda r: r if len(r) == 5 else str(r))(rows(page, "#task-table tr.task")), 10)
    robot_row("r1").click()
    wait_until("r1 again", lambda: (lambda r: r if r == ["1", "2"] else str(r))(rows(page, "#task-table tr.task")), 10)
    page.click("#task-filter-all")
    wait_until("'all' clears the filter",
               lambda: (lambda r: r if len(r) == 5 else str(r))(rows(page, "#task-table tr.task")), 10)
    check(page.get_attribute("#task-filter", "data-robot") == "", "#task-filter still names a robot")
    ok("a click on r2's row filters to tasks 3 and 5, the same again clears it; 'all' clears r1's")

    # 4. The form.
    stations = page.eval_on_selector_all("#task-stations option", "os => os.map(o => o.value)")
    check(stations == ["dock-1", "shelf-1"], f"#task-stations offers {stations}")
    page.fill("#task-pickup", "shelf-1")
    page.fill("#task-dropoff", "dock-1")
    page.fill("#task-deadline", "300")
    before = text(page, "#message")
    page.click("#task-add")
    reply = wait_message(page, before, "ok", r"dispatcher: task 6 added: shelf-1 to dock-1", "the added task's reply")
    with fleet.lock:
        added = [r for r in fleet.requests if r.action == task_request_t.ADD]
        copies = fleet.copies.get(added[-1].request_id) if added else None
    check(added and added[-1].pickup == "shelf-1" and added[-1].dropoff == "dock-1" and added[-1].deadline_s == 300.0,
          f"the dispatcher was asked {[(r.pickup, r.dropoff, r.deadline_s) for r in added]}")
    check(copies and copies >= 2, f"the panel sent the request {copies} times: once, and the dispatcher never answered it")
    wait_until("task 6 is listed", lambda: page.locator('#task-table tr[data-task-id="6"]').count() == 1 or "not yet", 10)
    ok(f"the form added shelf-1 to dock-1 within 300 s: {reply!r} (sent {copies} times with one id); task 6 listed")
    page.fill("#task-pickup", "nowhere")
    before = text(page, "#message")
    page.click("#task-add")
    refusal = wait_message(page, before, "error", r"pickup \"nowhere\" is not a station.*dock-1, shelf-1", "a refusal")
    ok(f"a pickup not in the lane graph is refused: {refusal!r}")

    # 5. Cancel.
    before = text(page, "#message")
    page.click('#task-table tr[data-task-id="2"] button.cancel-task')
    reply = wait_message(page, before, "ok", r"task 2 cancelled", "the cancel's reply")
    wait_until("task 2 is shown cancelled",
               lambda: page.get_attribute('#task-table tr[data-task-id="2"]', "data-state") == "cancelled" or "not yet", 10)
    ok(f"Cancel on task 2: {reply!r}; it is listed cancelled, without a Cancel button")

    # 6. No dispatcher answering.
    fleet.answering = False
    page.fill("#task-pickup", "dock-1")
    page.fill("#task-dropoff", "shelf-1")
    page.fill("#task-deadline", "")
    before = text(page, "#message")
    page.click("#task-add")
    error = wait_message(page, before, "error", r"no dispatcher answered.*docs/tasks\.md", "the timeout", timeout_s=30)
    check("diddy-dbwriter" in error, f"the timeout does not say what to start: {error!r}")
    ok(f"no dispatcher answering: {error!r}")

    # 7. The console: the refusal (400) and the timeout (504) above are the only failed loads.
    asked = [r for r in console.resources if r[1].endswith("/api/task")]
    check(len(asked) == 2 and "400" in asked[0][2] and "504" in asked[1][2], f"failed task requests: {asked}")
    console.resources = [r for r in console.resources if r not in asked]
    check_console(console)


def run_with_fleet(browser, args, console, pages):
    fleet = FakeFleet(args.lanes)
    try:
        run(browser, args, console, pages, fleet)
    finally:
        fleet.stopping = True


if __name__ == "__main__":
    sys.exit(browser_test_main(__doc__, "control-panel-fleet", run_with_fleet, ("--url", "--lanes", "--work")))
