#!/usr/bin/env python3
"""The control panel in a real browser, against a running simulated robot.

Run by tests/e2e/control_panel.sh, which starts the hosts: "sim" with the simulation loop
and a panel on loopback (no token), "remote" with only a panel bound to 0.0.0.0 (token
needed for control). This script drives Debian's chromium, headless, with Playwright
(never a browser of Playwright's own), through the page's hooks of docs/control-panel.md:

  1. the page loads and shows the robot where the simulator starts it; the install list
     offers no hardware driver or fake world in this simulation and says why; the panel's
     own row has no buttons, an ACTIVE row no Start; before any state, "no data yet" is
     drawn unlike "live";
  2. a destination set by the form: the robot moves (#robot-estimate moves, #prop-state is
     not STOPPED on the way) and arrives (STOPPED within the pathfinder's margin);
  3. a destination set by clicking the arena, where the page's own drawing puts that point:
     the same;
  4. a component stopped and started with its buttons: its .state cell reads RESOLVED, then
     ACTIVE, and diddy-ctl agrees, and only the buttons its state allows are shown; an
     in-process component has an Isolate button;
  5. the remote panel refuses control without the token (403; the page says so in
     #message) and accepts it with the token it logged;
  6. the simulator stopped (diddy-ctl stop simulator): the true pose is marked "no data
     since HH:MM:SS" within quiet_after_ms;
  7. no JavaScript error in the browser's console; screenshots in --work.

Prints "ok - ..." per check; on the first failure "FAIL: ...", a screenshot of the page as
it was (control-panel-e2e-failure.png) and the console, and exits 1.
"""

import argparse
import json
import re
import subprocess
import sys
import time
import urllib.error
import urllib.request

from playwright.sync_api import Error as PlaywrightError
from playwright.sync_api import sync_playwright

from panel_browser import launch_chromium, new_panel_context, screenshot

MOVING_STATES = {"FORWARD", "BREAKING", "ROTATE_LEFT", "ROTATE_RIGHT", "REVERSE"}


class Failure(Exception):
    pass


def ok(what):
    print(f"ok - {what}", flush=True)


def check(condition, what):
    if not condition:
        raise Failure(what)


def wait_until(what, probe, timeout_s, interval_s=0.1):
    """Calls probe() until it returns a true value that is not a string, and returns that; a
    string says what was seen instead. Fails with the last value seen."""
    deadline = time.monotonic() + timeout_s
    last = None
    while True:
        try:
            last = probe()
        except PlaywrightError as error:  # an element not there yet, say
            last = f"({error.message.splitlines()[0]})"
        if last and not isinstance(last, str):
            return last
        if time.monotonic() > deadline:
            raise Failure(f"{what}: not within {timeout_s:g} s; last seen: {last!r}")
        time.sleep(interval_s)


def http(method, url, body=None, token=None, timeout_s=10):
    """(status, JSON answer) of one request; the answer is None when it is not JSON."""
    data = None if body is None else json.dumps(body).encode()
    request = urllib.request.Request(url, data=data, method=method)
    if body is not None:
        request.add_header("Content-Type", "application/json")
    if token is not None:
        request.add_header("X-Diddy-Token", token)
    try:
        with urllib.request.urlopen(request, timeout=timeout_s) as response:
            status, text = response.status, response.read().decode()
    except urllib.error.HTTPError as error:
        status, text = error.code, error.read().decode()
    try:
        return status, json.loads(text)
    except ValueError:
        return status, None


def api_state(base):
    status, state = http("GET", base + "api/state")
    check(status == 200 and isinstance(state, dict), f"GET {base}api/state answered {status}: {state!r}")
    return state


def ctl_state(ctl, host, component):
    """The component's state as diddy-ctl --json list reports it (not the page)."""
    out = subprocess.run([ctl, "--host", host, "--json", "list"], capture_output=True, text=True, timeout=15)
    check(out.returncode == 0, f"diddy-ctl --host {host} --json list exited {out.returncode}: {out.stderr}")
    for h in json.loads(out.stdout):
        for c in h["components"]:
            if c["name"] == component:
                return c["state"]
    return "ABSENT"


def marker(page, selector):
    """A marker's data-x, data-y (m) and its centre on screen, relative to svg#arena's top-left."""
    found = page.evaluate("""selector => {
        const e = document.querySelector(selector), arena = document.querySelector('svg#arena');
        if (!e || !arena) return null;
        const a = arena.getBoundingClientRect(), r = e.getBoundingClientRect();
        return {x: e.getAttribute('data-x'), y: e.getAttribute('data-y'),
                bearing: e.getAttribute('data-bearing'),
                cx: r.x + r.width / 2 - a.x, cy: r.y + r.height / 2 - a.y,
                w: r.width, h: r.height, arena_w: a.width, arena_h: a.height};
    }""", selector)
    if not found:
        return None
    for key in ("x", "y"):
        try:
            found[key] = float(found[key])
        except (TypeError, ValueError):
            return None
    return found


def world_to_screen(page, x, y):
    """Where the page draws (x, y) m, in the page's CSS pixels."""
    return page.evaluate("""([x, y]) => {
        const p = new DOMPoint(x, y).matrixTransform(document.getElementById('world').getScreenCTM());
        return [p.x, p.y];
    }""", [x, y])


def map_image(page):
    return page.evaluate("""() => {
        const e = document.getElementById('map-image');
        const f = document.getElementById('arena-floor').getBoundingClientRect();
        const r = e.getBoundingClientRect();
        return {source: e.getAttribute('data-map-source'), map: e.getAttribute('data-map'),
                version: e.getAttribute('data-version'), sensed: e.getAttribute('data-sensed'),
                href: !!e.getAttribute('href'),
                box: [r.x, r.y, r.width, r.height], floor: [f.x, f.y, f.width, f.height]};
    }""")


def text(page, selector):
    return (page.locator(selector).first.text_content(timeout=15000) or "").strip()


def number_in(s):
    match = re.search(r"[-+]?\d+(?:\.\d+)?", s)
    return float(match.group()) if match else None


def wait_message(page, before, css_class, pattern, what, timeout_s=20):
    """#message: a text other than `before`, with class css_class, matching pattern."""
    def probe():
        m = page.locator("#message")
        t = (m.text_content(timeout=5000) or "").strip()
        classes = (m.get_attribute("class", timeout=5000) or "").split()
        if t and t != before and css_class in classes and re.search(pattern, t, re.I):
            return {"text": t}
        return f"text {t!r}, class {classes}"
    return wait_until(what, probe, timeout_s)["text"]


class Console:
    """Every console message and uncaught exception of the pages, for the final check."""

    def __init__(self):
        self.errors = []       # JavaScript: console.error() and uncaught exceptions
        self.resources = []    # "Failed to load resource": (page name, url, text)
        self.log = []

    def watch(self, page, name):
        page.on("console", lambda m: self._console(name, m))
        page.on("pageerror", lambda e: self._pageerror(name, e))

    def _console(self, name, message):
        self.log.append(f"[{name}] {message.type}: {message.text}")
        if message.type != "error":
            return
        if message.text.startswith("Failed to load resource"):
            self.resources.append((name, (message.location or {}).get("url", ""), message.text))
        else:
            self.errors.append(f"[{name}] console.error: {message.text} at {message.location}")

    def _pageerror(self, name, error):
        self.log.append(f"[{name}] uncaught: {error}")
        self.errors.append(f"[{name}] uncaught exception: {error}")


def check_console(console):
    """No JavaScript error and no resource that failed to load (but the favicon) on any page."""
    unexpected = [r for r in console.resources if not r[1].endswith("/favicon.ico")]
    check(not console.errors, "JavaScript errors in the console:\n  " + "\n  ".join(console.errors))
    check(not unexpected, "resources that failed to load:\n  " + "\n  ".join(map(str, unexpected)))
    ok(f"no JavaScript error in the console ({len(console.log)} console lines)")


def in_browser(work, prefix, test):
    """Runs test(browser, console, pages) in Debian's chromium, headless; pages maps a name to
    each page the test opened. On the first failure prints "FAIL: ...", a screenshot of each
    page (WORK/PREFIX-failure-NAME.png) and the console, and returns 1; else 0."""
    console = Console()
    pages = {}
    with sync_playwright() as playwright:
        browser = launch_chromium(playwright)
        print(f"# chromium {browser.version}, Playwright driving it headless", flush=True)
        try:
            test(browser, console, pages)
        except (Failure, PlaywrightError) as failure:
            print(f"FAIL: {failure}", file=sys.stderr)
            for name, page in pages.items():
                try:
                    path = screenshot(page, f"{work}/{prefix}-failure-{name}.png")
                    print(f"# the {name} page at the failure: {path}", file=sys.stderr)
                except PlaywrightError as error:
                    print(f"# no screenshot of the {name} page: {error.message}", file=sys.stderr)
            print("# the browser's console:\n" + "\n".join(console.log[-80:]), file=sys.stderr)
            return 1
        finally:
            browser.close()
    return 0


def open_panel(browser, url, console, pages, name):
    """A page of the panel at url in a context of the panel's window size, watched by console,
    in pages as name (for the screenshots at a failure)."""
    page = new_panel_context(browser).new_page()
    page.set_default_timeout(30000)
    pages[name] = page
    console.watch(page, name)
    page.goto(url)
    return page


def browser_test_main(doc, prefix, run, arguments=("--url", "--work")):
    """The main() of a browser test: its arguments (each required), then run(browser, args,
    console, pages) in chromium by in_browser, screenshots named PREFIX-... in --work."""
    parser = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    for argument in arguments:
        parser.add_argument(argument, required=True)
    args = parser.parse_args()
    return in_browser(args.work, prefix, lambda browser, console, pages: run(browser, args, console, pages))


def travel_and_arrive(page, base, destination, margin, what, timeout_s):
    """Watches the page until the robot has moved and stands STOPPED at the destination."""
    start = marker(page, "#robot-estimate")
    check(start is not None, f"{what}: no #robot-estimate with data-x and data-y")
    seen_states, seen_positions = set(), [(start["x"], start["y"])]
    deadline = time.monotonic() + timeout_s
    dx, dy = destination
    while True:
        try:
            state_text = text(page, "#prop-state")
            m = marker(page, "#robot-estimate")
        except PlaywrightError as error:  # a busy machine: try again until the deadline
            state_text, m = f"({error.message.splitlines()[0]})", None
        seen_states.add(state_text)
        if m:
            seen_positions.append((m["x"], m["y"]))
        moving = bool(seen_states & MOVING_STATES) or any(
            abs(x - start["x"]) > 0.05 or abs(y - start["y"]) > 0.05 for x, y in seen_positions)
        if (moving and state_text == "STOPPED" and m and abs(m["x"] - dx) <= margin and abs(m["y"] - dy) <= margin):
            break
        if time.monotonic() > deadline:
            raise Failure(f"{what}: the robot did not stop at ({dx:.2f}, {dy:.2f}) within {timeout_s} s: "
                          f"#prop-state {state_text!r}, #robot-estimate {m}, states seen {sorted(seen_states)}")
        time.sleep(0.1)
    end = m
    check(seen_states & MOVING_STATES,
          f"{what}: #prop-state never showed a moving state on the way, only {sorted(seen_states)}")
    ok(f"{what}: #prop-state went through {sorted(seen_states & MOVING_STATES)} and reads STOPPED")
    ok(f"{what}: #robot-estimate moved from ({start['x']:.3f}, {start['y']:.3f}) to ({end['x']:.3f}, {end['y']:.3f}), "
       f"within the pathfinder's margin {margin} m of ({dx:.3f}, {dy:.3f}) in x and in y")
    screen = ((end["cx"] - start["cx"]) ** 2 + (end["cy"] - start["cy"]) ** 2) ** 0.5
    check(screen > 10, f"{what}: the marker's data moved but it stayed where it was drawn "
                       f"(from ({start['cx']:.0f}, {start['cy']:.0f}) px to ({end['cx']:.0f}, {end['cy']:.0f}) px)")
    check((end["cx"] - start["cx"]) * (dx - start["x"]) >= 0 and (end["cy"] - start["cy"]) * (dy - start["y"]) <= 0,
          f"{what}: the marker moved the wrong way on screen (x east is right, y north is up): "
          f"{start} -> {end}")
    ok(f"{what}: the marker moved {screen:.0f} px on screen, right for east and up for north")
    # The pathfinder's own view: it has arrived (no destination) and comes to stand still. Just
    # after the arrival its estimate may still carry a little speed, which it brakes away
    # (BREAKING, with no destination): wait for the standstill, however slowly a busy machine
    # gets there.
    deadline = time.monotonic() + 15
    while True:
        state = api_state(base)
        estimate, truth = state["estimate"], state["truth"]
        check(estimate["destination"] is None, f"{what}: /api/state says the pathfinder has not arrived: {estimate}")
        if estimate["movement_state"] == "STOPPED":
            break
        check(time.monotonic() < deadline,
              f"{what}: /api/state: the pathfinder arrived but did not stand still within 15 s: {estimate}")
        time.sleep(0.1)
    check(abs(truth["x"] - dx) <= 2 * margin and abs(truth["y"] - dy) <= 2 * margin,
          f"{what}: the true pose {truth} is not near the destination ({dx}, {dy})")
    ok(f"{what}: /api/state: the pathfinder dropped the destination; the true pose ({truth['x']:.3f}, {truth['y']:.3f}) "
       f"is within {2 * margin:.2f} m of it")
    # The properties show the same position.
    for axis, value in (("x", end["x"]), ("y", end["y"])):
        shown = number_in(text(page, f"#prop-{axis}"))
        check(shown is not None and abs(shown - value) <= 0.06,
              f"{what}: #prop-{axis} reads {text(page, f'#prop-{axis}')!r}, the marker says {value:.3f}")
    ok(f"{what}: #prop-x and #prop-y read the marker's position")
    return start, end


def visible_verbs(row):
    return [b.get_attribute("data-verb") for b in row.locator("button[data-verb]").all() if b.is_visible()]


def check_buttons_and_install_list(page, base, host):
    """Only what can be done: the state's verbs, none on the panel itself, no drivers in a simulation."""
    robot = page.locator(f'tr.component[data-host="{host}"][data-component="robot"]')
    verbs = visible_verbs(robot)
    check(verbs == ["stop", "reload", "isolate", "uninstall"], f"the ACTIVE robot's row shows {verbs}")
    itself = page.locator(f'tr.component[data-host="{host}"][data-component="control_panel"]')
    check(visible_verbs(itself) == [] and "diddy-ctl" in (itself.locator(".actions").text_content() or ""),
          f"the panel's own row shows {visible_verbs(itself)}, {itself.locator('.actions').text_content()!r}")
    ok(f"the ACTIVE robot's row shows {verbs}, no Start; the panel's own row no button, and says diddy-ctl")
    status, answer = http("GET", base + "api/libraries")
    check(status == 200 and answer["libraries"], f"GET /api/libraries answered {status}: {answer!r}")
    drivers = [p for p in answer["libraries"] if "/hw/" in p or "/fakes/" in p]
    check(not drivers and "simulated time" in answer["left_out"],
          f"in a simulation /api/libraries offers {drivers}, left_out {answer['left_out']!r}")
    wait_until("#install-note says what is left out",
               lambda: "simulated time" in (page.locator("#install-note").text_content() or "")
               and page.locator("#install-note").is_visible() or "no note", 20)
    offered = page.locator("#install-path option").evaluate_all("options => options.map(o => o.value)")
    check(offered == answer["libraries"], f"#install-path offers {offered}, /api/libraries {answer['libraries']}")
    ok(f"the install list offers {len(offered)} libraries, no driver or fake: "
       f"{page.locator('#install-note').text_content()!r}")


def check_never_heard_is_not_live(context, base, page):
    """Before any state (the stream and /api/state held back), "no data yet" is not drawn as "live"."""
    held = context.new_page()
    try:
        for path in ("**/api/events", "**/api/state"):
            held.route(path, lambda route: None)  # never answered: no state arrives
        held.goto(base)
        badge = held.locator('[data-source="estimate"]')
        check((badge.text_content() or "").strip() == "no data yet", f"{badge.text_content()!r} before any state")
        color = lambda p: p.locator('[data-source="estimate"]').evaluate("e => getComputedStyle(e).color")
        live = page.locator('[data-source="estimate"]')
        check((live.text_content() or "").strip() == "live", f"the estimate's marker reads {live.text_content()!r}")
        check(color(held) != color(page), f"'no data yet' and 'live' are both drawn {color(page)}")
        ok(f"before any state 'no data yet' is drawn {color(held)}, 'live' {color(page)}")
    finally:
        held.close()


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--url", required=True, help="the loopback panel, e.g. http://127.0.0.1:8080/")
    parser.add_argument("--host", required=True, help="the host with the simulation loop and that panel")
    parser.add_argument("--remote-url", required=True, help="the panel bound beyond loopback")
    parser.add_argument("--remote-token", required=True, help="the token that panel logged")
    parser.add_argument("--ctl", required=True, help="diddy-ctl")
    parser.add_argument("--work", required=True, help="where the screenshots go")
    parser.add_argument("--quiet-after-ms", type=int, default=1000)
    parser.add_argument("--margin", type=float, default=0.10, help="the pathfinder's destination_margin_m")
    parser.add_argument("--start", type=float, nargs=2, default=(1.0, 1.0))
    args = parser.parse_args()
    base, remote = args.url, args.remote_url
    t_begin = time.monotonic()
    status = in_browser(args.work, "control-panel-e2e",
                        lambda browser, console, pages: run(browser, args, base, remote, console, pages))
    if status == 0:
        print(f"# the browser part took {time.monotonic() - t_begin:.1f} s", flush=True)
    return status


def run(browser, args, base, remote, console, pages):
    host, margin = args.host, args.margin
    context = new_panel_context(browser)
    page = context.new_page()
    page.set_default_timeout(30000)
    pages["loopback"] = page
    console.watch(page, "loopback")

    # 1. The page, and the robot where the simulator starts it.
    response = page.goto(base)
    check(response is not None and response.status == 200, f"GET {base} answered {response and response.status}")
    check(page.locator("svg#arena").count() == 1, "the page has no svg#arena")
    sx0, sy0 = args.start
    first = wait_until("the estimate is drawn at the start",
                       lambda: (lambda m: m if m and abs(m["x"] - sx0) <= 0.05 and abs(m["y"] - sy0) <= 0.05
                                and m["w"] > 0 else f"#robot-estimate {m}")(marker(page, "#robot-estimate")),
                       20)
    ok(f"the page loads; #robot-estimate is drawn at ({first['x']:.3f}, {first['y']:.3f}), "
       f"where the simulator starts the robot")
    state = api_state(base)
    check(state["panel"]["token_required"] is False, f"the loopback panel wants a token: {state['panel']}")
    hosts = {h["name"]: h for h in state["hosts"]}
    check(host in hosts, f"/api/state does not list host {host}: {list(hosts)}")
    components = {c["name"]: c["state"] for c in hosts[host]["components"]}
    for name in ("simulator", "pathfinder", "robot", "magnetometer", "accelerometer", "control_panel"):
        check(components.get(name) == "ACTIVE", f"/api/state: {name} on {host} is {components.get(name)}: {components}")
    ok(f"/api/state: no token needed on loopback; every component on {host} ACTIVE")
    row_state = f'tr.component[data-host="{host}"][data-component="robot"] .state'
    wait_until("the robot's row reads ACTIVE", lambda: text(page, row_state) == "ACTIVE" or text(page, row_state), 20)
    for plot in ("#plot-velocity", "#plot-bearing-error", "#plot-distance"):
        check(page.locator(plot).first.is_visible(), f"{plot} is not shown")
    ok("the component rows and the three plots are shown")
    check_buttons_and_install_list(page, base, host)
    check_never_heard_is_not_live(context, base, page)

    # 2. A destination by the form.
    form_dest = (2.5, 2.5)
    before = text(page, "#message")
    page.fill("#dest-x", str(form_dest[0]))
    page.fill("#dest-y", str(form_dest[1]))
    page.click("#travel")
    shown = wait_message(page, before, "ok", r"accepted", "the form's destination is answered in #message")
    ok(f"the form's Travel: #message reads {shown!r}")
    dest = wait_until("#destination shows the form's point",
                      lambda: (lambda m: m if m and abs(m["x"] - form_dest[0]) < 1e-3 and abs(m["y"] - form_dest[1]) < 1e-3
                               and m["w"] > 0 else f"#destination {m}")(marker(page, "#destination")), 20)
    commanded = api_state(base)["estimate"]["destination"]
    check(commanded and abs(commanded["x"] - form_dest[0]) < 1e-6 and abs(commanded["y"] - form_dest[1]) < 1e-6,
          f"/api/state: the pathfinder's destination is {commanded}, not {form_dest}")
    ok(f"#destination is drawn at {form_dest}, the pathfinder's destination")
    # The page's own scale, from two points it drew: the robot at the start and the destination.
    scale_x = (dest["cx"] - first["cx"]) / (form_dest[0] - first["x"])
    scale_y = (dest["cy"] - first["cy"]) / (form_dest[1] - first["y"])
    check(scale_x > 0 and scale_y < 0,
          f"the arena is not drawn x east to the right and y north up: {scale_x:.1f} px/m in x, {scale_y:.1f} in y")
    ok(f"the arena is drawn x to the right ({scale_x:.1f} px/m) and y up ({-scale_y:.1f} px/m)")
    travel_and_arrive(page, base, form_dest, margin, "form destination", 90)
    screenshot(page, f"{args.work}/control-panel-e2e-arrived.png")

    # 3. A destination by clicking the arena where the page draws (1.5, 3.2).
    aim = (1.5, 3.2)
    px = first["cx"] + scale_x * (aim[0] - first["x"])
    py = first["cy"] + scale_y * (aim[1] - first["y"])
    check(0 < px < dest["arena_w"] and 0 < py < dest["arena_h"], f"({px:.0f}, {py:.0f}) px is outside the arena")
    before = text(page, "#message")
    page.locator("svg#arena").click(position={"x": px, "y": py})
    shown = wait_message(page, before, "ok", r"accepted", "the click's destination is answered in #message")
    clicked = wait_until("#destination moves to the clicked point",
                         lambda: (lambda m: m if m and abs(m["x"] - form_dest[0]) + abs(m["y"] - form_dest[1]) > 0.01
                                  else f"#destination {m}")(marker(page, "#destination")), 20)
    check(abs(clicked["x"] - aim[0]) <= 0.25 and abs(clicked["y"] - aim[1]) <= 0.25,
          f"a click where the page draws {aim} set the destination ({clicked['x']:.3f}, {clicked['y']:.3f})")
    commanded = api_state(base)["estimate"]["destination"]
    check(commanded and abs(commanded["x"] - clicked["x"]) < 0.01 and abs(commanded["y"] - clicked["y"]) < 0.01,
          f"/api/state: the pathfinder's destination is {commanded}, the page shows ({clicked['x']}, {clicked['y']})")
    ok(f"a click on the arena at {aim} sets the destination ({clicked['x']:.3f}, {clicked['y']:.3f}); "
       f"#message reads {shown!r}")
    travel_and_arrive(page, base, (clicked["x"], clicked["y"]), margin, "clicked destination", 90)

    # 4. A component's Stop and Start buttons; the robot runs in-process, so it can be isolated.
    row = page.locator(f'tr.component[data-host="{host}"][data-component="robot"]')
    isolation = (row.locator(".isolation").text_content() or "").strip()
    check(row.locator("button[data-verb=isolate]").is_visible() and not isolation,
          f"the in-process robot's row should show an Isolate button and no isolation note, not {isolation!r}")
    ok("the in-process robot's row has an Isolate button")
    for verb, expected in (("stop", "RESOLVED"), ("start", "ACTIVE")):
        before = text(page, "#message")
        row.locator(f"button[data-verb={verb}]").click()
        wait_until(f"the robot's .state after {verb}",
                   lambda: text(page, row_state) == expected or f".state {text(page, row_state)!r}", 20)
        wait_until(f"the {expected} robot's row offers no {verb} again",
                   lambda: not row.locator(f"button[data-verb={verb}]").is_visible() or f"{verb} still shown", 20)
        shown = wait_message(page, before, "ok", r".", f"the host's reply to {verb} in #message")
        actual = ctl_state(args.ctl, host, "robot")
        check(actual == expected, f"after the page's {verb}, diddy-ctl says robot is {actual}, not {expected}")
        ok(f"the robot's {verb} button: .state reads {expected}, diddy-ctl agrees; #message reads {shown!r}")

    # 5. The panel bound beyond loopback: watching is free, control needs the token.
    rstate = api_state(remote)
    check(rstate["panel"]["token_required"] is True, f"the panel bound to 0.0.0.0 needs no token: {rstate['panel']}")
    ok("the remote panel's /api/state answers without a token and says control needs one")
    for token, which in ((None, "without a token"), ("not-" + args.remote_token, "with a wrong token")):
        status, answer = http("POST", remote + "api/route", {"action": "goto", "x": 3.0, "y": 3.0}, token=token)
        check(status == 403 and isinstance(answer, dict) and answer.get("ok") is False and answer.get("message"),
              f"POST /api/route {which} on the remote panel answered {status}: {answer!r}")
        ok(f"POST /api/route {which} is refused: 403, {answer['message']!r}")
    rpage = context.new_page()
    rpage.set_default_timeout(30000)
    pages["remote-no-token"] = rpage
    console.watch(rpage, "remote-no-token")
    rpage.goto(remote)
    rpage.fill("#dest-x", "3.0")
    rpage.fill("#dest-y", "3.0")
    rpage.click("#travel")
    shown = wait_message(rpage, "", "error", r"token|403|forbidden|refused",
                         "the page without the token shows the refusal in #message")
    ok(f"the remote page without the token: Travel is refused, #message (class error) reads {shown!r}")
    time.sleep(0.5)
    check(api_state(base)["estimate"]["destination"] is None, "a refused goto reached the pathfinder")
    ok("nothing refused reached the pathfinder: it has no destination")
    status, answer = http("POST", remote + "api/route", {"action": "goto", "x": 2.0, "y": 3.0}, token=args.remote_token)
    check(status == 200 and answer.get("ok") is True and re.search("accepted", answer.get("message", ""), re.I),
          f"POST /api/route with the logged token answered {status}: {answer!r}")
    commanded = wait_until("the pathfinder takes the token's goto",
                           lambda: api_state(base)["estimate"]["destination"] or "no destination", 10)
    check(abs(commanded["x"] - 2.0) < 1e-6 and abs(commanded["y"] - 3.0) < 1e-6, f"destination {commanded}")
    ok(f"POST /api/route with the logged token is accepted: {answer['message']!r}")
    tpage = context.new_page()
    tpage.set_default_timeout(30000)
    pages["remote-token"] = tpage
    console.watch(tpage, "remote-token")
    tpage.goto(f"{remote}?token={args.remote_token}")
    tpage.click("#cancel")
    shown = wait_message(tpage, "", "ok", r"accepted", "the page opened with the token link cancels")
    wait_until("the cancel reaches the pathfinder",
               lambda: api_state(base)["estimate"]["destination"] is None or "a destination still", 10)
    ok(f"the remote page opened with the logged link: Cancel is accepted, #message reads {shown!r}")
    tpage.close()
    rpage.close()
    del pages["remote-token"], pages["remote-no-token"]

    # 6. The simulator stopped: the true pose is "no data since".
    truth = page.locator('[data-source="truth"]')
    check(truth.count() >= 1, "no [data-source=truth] on the page")
    for i in range(truth.count()):
        classes = (truth.nth(i).get_attribute("class") or "").split()
        check("quiet" not in classes, f"[data-source=truth] is quiet while the simulator runs: {classes}")
    stop = subprocess.run([args.ctl, "--host", host, "stop", "simulator"], capture_output=True, text=True, timeout=15)
    check(stop.returncode == 0, f"diddy-ctl stop simulator: {stop.stdout}{stop.stderr}")
    stopped_at = time.monotonic()
    limit = args.quiet_after_ms / 1000 + 5

    def all_quiet():
        seen = []
        for i in range(truth.count()):
            element = truth.nth(i)
            classes = (element.get_attribute("class") or "").split()
            content = (element.text_content() or "").strip()
            seen.append((classes, content))
            if "quiet" not in classes or not re.search(r"no data since \d\d:\d\d:\d\d", content):
                return f"{seen}"
        return True
    wait_until("[data-source=truth] turns quiet", all_quiet, limit)
    after = time.monotonic() - stopped_at
    ok(f"diddy-ctl stop simulator: [data-source=truth] has class quiet and reads "
       f"{(truth.first.text_content() or '').strip()!r} after {after:.1f} s (quiet_after_ms {args.quiet_after_ms})")
    sim_state = f'tr.component[data-host="{host}"][data-component="simulator"] .state'
    wait_until("the simulator's row reads RESOLVED", lambda: text(page, sim_state) == "RESOLVED" or text(page, sim_state), 20)
    ok("the simulator's row reads RESOLVED")
    time.sleep(1.0)  # the page goes on updating with the simulator (and its clock) gone
    screenshot(page, f"{args.work}/control-panel-e2e.png")
    ok(f"screenshots: {args.work}/control-panel-e2e.png, {args.work}/control-panel-e2e-arrived.png")

    # 7. The console: no JavaScript error. The browser's own "Failed to load resource" lines
    # are allowed only for the refusals asked for above (403 on the page without the token).
    unexpected = [r for r in console.resources
                  if not (r[0] == "remote-no-token" and "403" in r[2])
                  and not r[1].endswith("/favicon.ico")]
    check(not console.errors, "JavaScript errors in the console:\n  " + "\n  ".join(console.errors))
    check(not unexpected, "resources that failed to load:\n  " + "\n  ".join(map(str, unexpected)))
    ok(f"no JavaScript error in the console ({len(console.log)} console lines, {len(console.resources)} "
       f"'Failed to load resource' lines, each an expected 403 or the favicon)")


if __name__ == "__main__":
    sys.exit(main())
