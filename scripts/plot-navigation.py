#!/usr/bin/env python3
"""Plots what diddy-nav-bench wrote: true against estimated trajectory of the fused estimator's
typical run (median final error) and worst run, for each route, with the estimate's 2-sigma
uncertainty ellipses along the way and at the end, and the destination margin; and beside it
(OUTPUT with -dead-reckoning before .svg) the thesis's dead reckoning's typical runs.

    scripts/plot-navigation.py [RESULTS_DIR] [OUTPUT.svg]
    defaults: bench-results/navigation RESULTS_DIR/trajectories.svg

The committed figures (docs/images/navigation-trajectories*.svg) are 100 seeds' runs: refresh
them only from a full run, by naming them (bench/README.md says how).

Needs matplotlib (Debian: apt-get install python3-matplotlib; or pip install matplotlib).
"""
import csv
import json
import math
import os
import sys

try:
    import matplotlib
    matplotlib.use("Agg")  # no display needed
    import matplotlib.pyplot as plt
    from matplotlib.patches import Ellipse, Rectangle
except ImportError:
    sys.exit("plot-navigation: needs matplotlib: apt-get install python3-matplotlib (or pip install matplotlib)")

ROUTES = {"prototype": [(2.5, 3.5)], "square": [(3.0, 1.0), (3.0, 3.0), (1.0, 3.0), (1.0, 1.0)]}
MARGIN = 0.10
ELLIPSE_EVERY_S = 20.0


def read(path):
    with open(path) as file:
        return [{key: float(value) for key, value in row.items()} for row in csv.DictReader(file)]


def ellipse(row, scale=2.0):
    """The 2-sigma ellipse of the position covariance of one trajectory row."""
    xx, xy, yy = row["xx"], row["xy"], row["yy"]
    mean = (xx + yy) / 2.0
    spread = math.sqrt(((xx - yy) / 2.0) ** 2 + xy ** 2)
    major, minor = mean + spread, max(mean - spread, 0.0)
    angle = math.degrees(0.5 * math.atan2(2.0 * xy, xx - yy))
    return Ellipse((row["x"], row["y"]), 2 * scale * math.sqrt(major), 2 * scale * math.sqrt(minor),
                   angle=angle, fill=False, color="tab:orange", linewidth=0.8)


def panel(axes, rows, route, title):
    axes.plot([r["true_x"] for r in rows], [r["true_y"] for r in rows], color="tab:blue", label="true")
    axes.plot([r["x"] for r in rows], [r["y"] for r in rows], color="tab:orange", linestyle="--", label="estimate")
    next_ellipse = 0.0
    for row in rows:
        if row["t_s"] >= next_ellipse and row["xx"] > 0:
            axes.add_patch(ellipse(row))
            next_ellipse = row["t_s"] + ELLIPSE_EVERY_S
    if rows[-1]["xx"] > 0:
        axes.add_patch(ellipse(rows[-1]))
    for x, y in route:
        axes.add_patch(Rectangle((x - MARGIN, y - MARGIN), 2 * MARGIN, 2 * MARGIN, fill=False, color="tab:green"))
        axes.plot([x], [y], marker="+", color="tab:green")
    last = rows[-1]
    error = math.hypot(last["true_x"] - route[-1][0], last["true_y"] - route[-1][1])
    axes.set_title(f"{title}: stopped {error * 100:.1f} cm from the destination", fontsize=9)
    axes.set_aspect("equal")
    axes.grid(True, linewidth=0.3)
    axes.set_xlabel("x (m, east)")
    axes.set_ylabel("y (m, north)")


def main():
    results = sys.argv[1] if len(sys.argv) > 1 else "bench-results/navigation"
    # Beside the results, never over the committed figures by default: a run of 10 seeds must not
    # replace the 100 seeds' plots in docs/images/.
    output = sys.argv[2] if len(sys.argv) > 2 else os.path.join(results, "trajectories.svg")
    summary_path = os.path.join(results, "navigation.json")
    if not os.path.exists(summary_path):
        sys.exit(f"plot-navigation: no {summary_path}: run build/bin/diddy-nav-bench --output {results} first")
    summary = json.load(open(summary_path))
    seeds = {(r["route"], r["estimator"]): r for r in summary["results"]}
    figure, grid = plt.subplots(2, 2, figsize=(11, 10))
    for row, route in enumerate(ROUTES):
        for column, which in enumerate(("typical", "worst")):
            path = os.path.join(results, f"{route}-fused-{which}.csv")
            if not os.path.exists(path):
                sys.exit(f"plot-navigation: no {path}: diddy-nav-bench ran without the fused estimator?")
            seed = seeds.get((route, "fused"), {}).get(f"{which}_seed", "?")
            panel(grid[row][column], read(path), ROUTES[route], f"{route}, {which} run (seed {seed})")
    grid[0][0].legend(loc="upper left", fontsize=8)
    figure.suptitle(f"The fused estimator on the \"{summary['sensors']}\" sensors, {summary['runs']} seeds: "
                    "true and estimated trajectory, 2-sigma ellipses every 20 s and at the end, the 0.10 m margin",
                    fontsize=10)
    figure.tight_layout()
    os.makedirs(os.path.dirname(output) or ".", exist_ok=True)
    figure.savefig(output)
    print(f"wrote {output}")

    if all(os.path.exists(os.path.join(results, f"{route}-dead_reckoning-typical.csv")) for route in ROUTES):
        figure, grid = plt.subplots(1, 2, figsize=(11, 5.5))
        for column, route in enumerate(ROUTES):
            rows = read(os.path.join(results, f"{route}-dead_reckoning-typical.csv"))
            seed = seeds.get((route, "dead_reckoning"), {}).get("typical_seed", "?")
            panel(grid[column], rows, ROUTES[route], f"{route}, dead reckoning, typical run (seed {seed})")
        grid[0].legend(loc="upper left", fontsize=8)
        figure.suptitle("The thesis's dead reckoning on the same sensors: the accelerometer's offset, integrated twice",
                        fontsize=10)
        figure.tight_layout()
        beside = output[:-4] + "-dead-reckoning.svg" if output.endswith(".svg") else output + "-dead-reckoning.svg"
        figure.savefig(beside)
        print(f"wrote {beside}")


if __name__ == "__main__":
    main()
