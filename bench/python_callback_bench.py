#!/usr/bin/env python3
"""What a Python control law called at every control tick costs a run (issue 17: a 4 Hz callback
must cost less than 5 % of a headless run's wall time).

  PYTHONPATH=build/python python3 bench/python_callback_bench.py [--scenario FILE] [--repeats N]
      [--set key=value ...] [--no-outputs] [--check 0.05]

In one process, the same scenario runs `repeats` times in each of three ways, interleaved (so that
a machine that is busy for a while slows all three alike):
  none    no callback (RunOptions::on_control unset), as `clever run` runs;
  noop    a Python callback that does nothing;
  law     a Python callback that reads every input (odometry, F/T, q, the controllers' output) and
          writes the arm goal and the platform command back unchanged.
Each run's wall time is the runner's own (summary["wall_time_s"]: set-up, loop and outputs, as the
CLI reports it), and beside it the process's CPU time over clever.run (time.process_time: what
other processes on a busy machine do not inflate, unlike the wall time). Printed: the best and median wall time of each way, and each way's best and median
over `none`'s, and the difference of the medians per call. The best-of ratio is the figure: the
least disturbed runs of each. A 4 Hz callback's cost is below the noise of a busy machine; to see
it, make the calls many (`--set control.f_c_hz=1000`: a call every physics tick) and read the cost
per call. --check LIMIT exits
1 when the noop or law best-of ratio exceeds 1 + LIMIT.
"""
import argparse
import os
import statistics
import sys
import tempfile
import time

import clever


def noop(inp, out):
    pass


def law(inp, out):
    _ = (inp.tick, inp.t_s, inp.odometry, inp.ft, inp.q, inp.q_goal_prev, inp.gripper_opening_m)
    _ = (out.user_P, out.kappa, out.mode, out.tcp_goal_W, out.pref_W)
    out.q_goal = out.q_goal
    out.v_lin_mps = out.v_lin_mps
    out.v_rot_radps = out.v_rot_radps


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--scenario", default=os.path.join(here, "..", "scenarios", "zigzag_shunting.yaml"))
    ap.add_argument("--set", action="append", default=[], help="a --set override (repeatable)")
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--no-outputs", action="store_true", help="write no outputs (the loop alone)")
    ap.add_argument("--check", type=float, default=None, metavar="LIMIT")
    a = ap.parse_args()

    s = clever.load(a.scenario, set=a.set + ["expect=[]"])
    ways = {"none": None, "noop": noop, "law": law}
    walls = {k: [] for k in ways}
    cpus = {k: [] for k in ways}
    calls = {}
    sim_time_s = 0.0
    with tempfile.TemporaryDirectory(prefix="clever_pybench_") as tmp:
        for i in range(a.repeats):
            for name, fn in ways.items():
                counter = [0]

                def counted(inp, out, fn=fn, counter=counter):
                    counter[0] += 1
                    fn(inp, out)

                cpu0 = time.process_time()
                r = clever.run(s, out_dir=os.path.join(tmp, name), controller=counted if fn else None,
                               write_outputs=not a.no_outputs)
                if not r.summary["complete"]:
                    sys.exit(f"{name}: the run failed: {r.summary['failure']}")
                cpus[name].append(time.process_time() - cpu0)
                walls[name].append(r.summary["wall_time_s"])
                sim_time_s = r.summary["sim_time_s"]
                calls[name] = counter[0]
    # The counting wrapper is one more Python call per control tick in noop and law: it is in the
    # figures (so they are, if anything, high).
    print(f"scenario {s.name}: {sim_time_s:g} s simulated, control at {s.f_c_hz:g} Hz, "
          f"{a.repeats} runs of each, outputs {'off' if a.no_outputs else 'on'}")
    failed = False
    for what, times in (("wall", walls), ("cpu", cpus)):
        base_best, base_median = min(times["none"]), statistics.median(times["none"])
        for name in ways:
            best, median = min(times[name]), statistics.median(times[name])
            line = f"{what:4s} {name:5s} calls {calls[name]:5d}  best {best:7.3f} s  median {median:7.3f} s"
            if name != "none":
                ratio = best / base_best
                line += f"  ratio best {ratio:.4f}  median {median / base_median:.4f}"
                if calls[name]:
                    per_call = (median - base_median) / calls[name]
                    line += f"  per call (medians) {per_call * 1e6:+.1f} us"
                if what == "wall" and a.check is not None and ratio > 1 + a.check:
                    failed = True
                    line += f"  > {1 + a.check:g}: FAIL"
            print(line)
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
