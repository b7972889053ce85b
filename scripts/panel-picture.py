#!/usr/bin/env python3
"""The picture of the control panel while the robot drives to a goal (docs/images/panel.png).

Run by scripts/refresh-panel-picture.sh, which starts the simulation in a private network and
runs this in the browser test's venv. It opens the panel with the browser test's chromium and
window (tests/e2e/panel/panel_browser.py), sends the robot to the goal with the page's own
form, waits until the page shows it driving, most of the way there, and saves the window.
"""

import argparse
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "e2e", "panel"))

from playwright.sync_api import sync_playwright  # noqa: E402

from panel_browser import launch_chromium, new_panel_context, screenshot  # noqa: E402
from panel_e2e import marker, text, wait_until  # noqa: E402  the browser test's own probes


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--url", required=True, help="the panel, e.g. http://127.0.0.1:8080/")
    parser.add_argument("--output", required=True, help="the PNG to write")
    parser.add_argument("--goal", type=float, nargs=2, default=(2.5, 3.5), help="where the robot drives")
    parser.add_argument("--start", type=float, nargs=2, default=(1.0, 1.0), help="where the simulator starts it")
    parser.add_argument("--share", type=float, default=0.6,
                        help="how much of the way the robot has driven in the picture (default 0.6)")
    parser.add_argument("--timeout", type=float, default=300, help="seconds to wait for the drive (real time)")
    args = parser.parse_args()
    (sx, sy), (gx, gy) = args.start, args.goal
    way = math.hypot(gx - sx, gy - sy)

    with sync_playwright() as playwright:
        browser = launch_chromium(playwright)
        try:
            page = new_panel_context(browser).new_page()
            page.set_default_timeout(30000)
            page.goto(args.url)
            wait_until("the robot is drawn where the simulator starts it",
                       lambda: (lambda m: m if m and math.hypot(m["x"] - sx, m["y"] - sy) <= 0.05
                                else f"#robot-estimate {m}")(marker(page, "#robot-estimate")), 30)
            page.fill("#dest-x", str(gx))
            page.fill("#dest-y", str(gy))
            page.click("#travel")

            def driving_far_enough():
                m = marker(page, "#robot-estimate")
                state = text(page, "#prop-state")
                if m and state == "FORWARD" and math.hypot(m["x"] - sx, m["y"] - sy) >= args.share * way:
                    return m
                return f"#prop-state {state!r}, #robot-estimate {m}"
            where = wait_until(f"the robot drives, {args.share:.0%} of the way to ({gx}, {gy})",
                               driving_far_enough, args.timeout, interval_s=0.2)
            screenshot(page, args.output, full_page=False)
            print(f"panel-picture: {args.output}: the robot at ({where['x']:.2f}, {where['y']:.2f}) "
                  f"on its way to ({gx}, {gy})")
        finally:
            browser.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
