#!/usr/bin/env python3
"""The zigzag figure of the README (paper section 4.7, Figures 9 and 10) from Python: runs
scenarios/zigzag_classic.yaml and scenarios/zigzag_shunting.yaml with the `clever` package and draws
both x-y paths side by side with matplotlib, in the platform's start frame (forward up, left to the
left): the platform reference point in blue, the tool in red, the platform's outline at the start
(dashed) and the end (solid), the sideways goal in green, the ratio in the box.

  PYTHONPATH=build/python python3 examples/zigzag_figure.py [--out zigzag_xy.png] [--only shunting]
"""
import argparse
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import clever  # noqa: E402

PLATFORM_LENGTH_M, PLATFORM_WIDTH_M = 0.9, 0.6  # the outline tools/plot draws


def start_frame(traj):
    """Maps W coordinates into the platform's start frame, drawn as (left, forward)."""
    x0, y0, yaw0 = traj["base_x"][0], traj["base_y"][0], traj["base_yaw"][0]
    c, s = math.cos(yaw0), math.sin(yaw0)

    def to_start(x, y):
        dx, dy = np.asarray(x) - x0, np.asarray(y) - y0
        forward, left = c * dx + s * dy, -s * dx + c * dy
        return -left, forward  # horizontal: right positive, so left is drawn to the left

    return to_start, yaw0


def outline(traj, i, to_start):
    x, y, yaw = traj["base_x"][i], traj["base_y"][i], traj["base_yaw"][i]
    half_l, half_w = PLATFORM_LENGTH_M / 2, PLATFORM_WIDTH_M / 2
    corners = [(half_l, half_w), (half_l, -half_w), (-half_l, -half_w), (-half_l, half_w), (half_l, half_w)]
    xs = [x + math.cos(yaw) * a - math.sin(yaw) * b for a, b in corners]
    ys = [y + math.sin(yaw) * a + math.cos(yaw) * b for a, b in corners]
    return to_start(xs, ys)


def draw(ax, result, goal_m, title):
    t = result.trajectory
    to_start, _ = start_frame(t)
    for i in np.linspace(0, len(t["t"]) - 1, 12).astype(int)[1:-1]:
        ax.plot(*outline(t, i, to_start), color="0.8", lw=0.8)
    ax.plot(*outline(t, 0, to_start), "k--", lw=1)
    ax.plot(*outline(t, -1, to_start), "k-", lw=1)
    ax.plot(*to_start(t["base_x"], t["base_y"]), color="tab:blue", label="platform reference point")
    ax.plot(*to_start(t["tcp_x"], t["tcp_y"]), color="tab:red", label="tool (TCP)")
    ax.axvline(-goal_m, color="tab:green", lw=1, label=f"sideways goal ({goal_m:g} m to the left)")
    m = result.summary["metrics"]
    ax.text(0.02, 0.02,
            f"lateral {m['base_lateral_displacement_m']:.3f} m, forward {m['base_forward_displacement_m']:.3f} m\n"
            f"yaw change {m['base_yaw_change_rad']:.3f} rad, tool path {m['tcp_guided_path_length_m']:.3f} m\n"
            f"lateral per tool path {m['lateral_per_tool_path']:.3f}",
            transform=ax.transAxes, fontsize=8, va="bottom", bbox=dict(facecolor="white", alpha=0.8))
    ax.set_title(title)
    ax.set_xlabel("right (m, platform start frame)")
    ax.set_ylabel("forward (m)")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, lw=0.3)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default="zigzag_xy.png")
    ap.add_argument("--only", choices=["classic", "shunting"])
    a = ap.parse_args()
    names = [a.only] if a.only else ["classic", "shunting"]
    fig, axes = plt.subplots(1, len(names), figsize=(6 * len(names), 6), squeeze=False)
    for ax, name in zip(axes[0], names):
        s = clever.load(clever.scenario_path(f"zigzag_{name}"))
        r = clever.run(s)
        print(f"zigzag_{name}: passed {r.summary['passed']}, {r.summary['sim_time_s']:.2f} s simulated in "
              f"{r.summary['wall_time_s']:.2f} s, lateral per tool path "
              f"{r.summary['metrics']['lateral_per_tool_path']:.3f}")
        m = r.summary["metrics"]
        goal = m["base_lateral_displacement_m"] - m["sideways_goal_error_m"]  # the segment's lateral_goal_m
        draw(ax, r, goal, f"zigzag_{name}" + (" (Figure 9)" if name == "classic" else " (Figure 10)"))
    axes[0][0].legend(loc="upper right", fontsize=8)
    fig.tight_layout()
    fig.savefig(a.out, dpi=120)
    print("wrote", os.path.abspath(a.out))


if __name__ == "__main__":
    main()
