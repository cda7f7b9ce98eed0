#!/usr/bin/env python3
"""A small sweep from Python: the classic and the shunting zigzag workers over a few sideways goals
(the held-out goals of sweeps/zigzag_*_goals.sweep.yaml, one seed), each run in this process with
`clever.run`; the table of results as a pandas DataFrame, printed and written as CSV.

  PYTHONPATH=build/python python3 examples/sweep.py [--goals 0.4,1.1] [--out sweep.csv]

The same variants as `clever sweep` with that file's `set` (255 s at most, the worker's segment 238 s;
each run ends 5 s after the worker is done).
"""
import argparse
import os

import pandas

import clever


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--goals", default="0.4,1.1", help="sideways goals, m (comma-separated; left > 0)")
    ap.add_argument("--seed", type=int, default=11)
    ap.add_argument("--out", default="sweep.csv")
    a = ap.parse_args()
    rows = []
    for strategy in ("classic", "shunting"):
        for goal in (float(g) for g in a.goals.split(",")):
            s = clever.load(clever.scenario_path(f"zigzag_{strategy}"), set=[
                "expect=[]", "duration_s=255", "operator.segments.0.duration_s=238",
                f"operator.segments.0.lateral_goal_m={goal}", f"seed={a.seed}"])
            r = clever.run(s, write_outputs=False)  # the metrics are all this table needs
            m = r.summary["metrics"]
            rows.append({
                "strategy": strategy, "goal_m": goal, "complete": r.summary["complete"],
                "done_s": m["operator_done_time_s"],
                "lateral_m": m["base_lateral_displacement_m"],
                "forward_m": m["base_forward_displacement_m"],
                "yaw_change_rad": m["base_yaw_change_rad"],
                "tool_path_m": m["tcp_guided_path_length_m"],
                "lateral_per_tool_path": m["lateral_per_tool_path"],
                "wall_s": r.summary["wall_time_s"],
            })
            print(f"{strategy:8s} goal {goal:+.2f} m: lateral {m['base_lateral_displacement_m']:+.3f} m, "
                  f"ratio {m['lateral_per_tool_path']:.3f}", flush=True)
    df = pandas.DataFrame(rows)
    ratio = df.pivot(index="goal_m", columns="strategy", values="lateral_per_tool_path")
    ratio["shunting / classic"] = ratio["shunting"] / ratio["classic"]
    print(df.to_string(index=False, float_format=lambda v: f"{v:.3f}"))
    print(ratio.to_string(float_format=lambda v: f"{v:.3f}"))
    df.to_csv(a.out, index=False)
    print("wrote", os.path.abspath(a.out))


if __name__ == "__main__":
    main()
