#!/usr/bin/env python3
"""The control panel's fleet view in a real browser, against a real fleet in lockstep.

Run by tests/e2e/control_panel_fleet_live.sh: the warehouse with r1 at dock-1 and r2 at dock-2
under traffic, the dispatcher, diddy-dbwriter, and host "panel" with a panel on loopback.
Debian's chromium, headless, through the page's hooks of docs/control-panel.md:

  1. both robots drawn where the simulator starts them, idle; the lane graph's stations offered;
  2. the form adds shelf-3-low to shelf-3-high: the dispatcher's reply shows (#message ok);
  3. the task is given to a robot; a click on that robot's marker filters the list to it, and its
     row names the task; its route is drawn while it drives;
  4. the task is delivered;
  5. no JavaScript error in the console; a screenshot in --work.
"""

import sys

from panel_browser import screenshot
from panel_e2e import browser_test_main, check, check_console, ok, open_panel, text, wait_message, wait_until

STARTS = {"r1": (4.25, 0.35), "r2": (7.00, 0.35)}


def task_row(page, attribute):
    row = page.locator('#task-table tr[data-task-id="1"]')
    return row.get_attribute(attribute) if row.count() == 1 else None


def run(browser, args, console, pages):
    page = open_panel(browser, args.url, console, pages, "panel")

    # 1. The robots.
    wait_until("#fleet is shown", lambda: page.locator("#fleet").is_visible() or "hidden", 20)
    for name, (x, y) in STARTS.items():
        def at_start():
            marker = page.locator(f'.fleet-robot[data-robot="{name}"] .fleet-estimate')
            if marker.count() != 1:
                return f"{marker.count()} markers"
            mx, my = float(marker.get_attribute("data-x")), float(marker.get_attribute("data-y"))
            return (mx, my) if abs(mx - x) < 0.3 and abs(my - y) < 0.3 else f"at ({mx}, {my})"
        where = wait_until(f"{name} drawn at its start", at_start, 20)
        check(page.locator(f'.fleet-robot[data-robot="{name}"] .fleet-truth').count() == 1, f"{name}: no true pose")
        ok(f"{name} drawn at ({where[0]:.2f}, {where[1]:.2f}) with its true pose")
    stations = wait_until("the lane graph's stations",
                          lambda: page.eval_on_selector_all("#task-stations option", "os => os.map(o => o.value)") or
                          "none", 10)
    check("shelf-3-low" in stations and "shelf-3-high" in stations, f"#task-stations offers {stations}")
    ok(f"#task-stations offers the lane graph's {len(stations)} stations")

    # 2. The form.
    page.fill("#task-pickup", "shelf-3-low")
    page.fill("#task-dropoff", "shelf-3-high")
    before = text(page, "#message")
    page.click("#task-add")
    reply = wait_message(page, before, "ok", r"task 1 added: shelf-3-low to shelf-3-high", "the dispatcher's reply", 30)
    ok(f"the form added a task: {reply!r}")

    # 3. Given to a robot; the filter.
    robot = wait_until("task 1 given to a robot",
                       lambda: (lambda r: {"robot": r} if r else "not yet")(task_row(page, "data-robot")), 60)["robot"]
    page.locator(f'.fleet-robot[data-robot="{robot}"] .fleet-estimate').click()
    wait_until(f"the list filtered to {robot}",
               lambda: page.get_attribute("#task-filter", "data-robot") == robot or "not filtered", 10)
    other = "r2" if robot == "r1" else "r1"
    check(page.locator(f'#task-table tr.task[data-robot="{other}"]').count() == 0, f"{other}'s tasks still listed")
    current = wait_until(f"{robot}'s row names task 1",
                         lambda: (lambda t: {"text": t} if t.startswith("#1 ") else t or "empty")(
                             text(page, f'#fleet-robots tr[data-robot="{robot}"] .current-task')), 60)["text"]
    ok(f"task 1 went to {robot}; a click on its marker filters the list to it; its row: {current!r}")
    wait_until(f"{robot}'s route drawn", lambda: page.locator(f'.fleet-robot[data-robot="{robot}"] .fleet-route').count()
               == 1 or "no route", 60)
    screenshot(page, f"{args.work}/control-panel-fleet-live.png")
    ok(f"{robot}'s route is drawn")

    # 4. Delivered.
    wait_until("task 1 delivered", lambda: task_row(page, "data-state") == "delivered" or task_row(page, "data-state"),
               240)
    ok("task 1 is shown delivered")
    check_console(console)


if __name__ == "__main__":
    sys.exit(browser_test_main(__doc__, "control-panel-fleet-live", run))
