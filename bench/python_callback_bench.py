#!/usr/bin/env python3
"""What a Python control law called at every control tick costs a run (issue 17: a 4 Hz callback
must cost less than 5 % of a headless run's wall time).

  PYTHONPATH=build/python python3 bench/python_callback_bench.py [--scenario FILE] [--repeats N]
      [--set key=value ...] [--no-outputs] [--check 0.05]

In one process, the same scenario runs `repeats` times in each of three ways, interleaved, each
round starting with the next way (so that a machine that is busy for a while slows all alike):
  none    no callback (RunOptions::on_control unset), as `clever run` runs;
  noop    a Python callback that does nothing;
  law     a Python callback that reads every input (odometry, F/T, q, the controllers' output) and
          writes the arm goal and the platform command back unchanged;
  op      (with --operator) a Python operator callback at every physics tick that returns None.
Each run's wall time is the runner's own (summary["wall_time_s"]: set-up, loop and outputs, as the
CLI reports it), and beside it the process's CPU time over clever.run (time.process_time: less
inflated by other processes than the wall time, not immune). Printed: the best and median time of
each way, each way's best and median over `none`'s, the cost of one call (the difference of the best-of times over the number of calls)
and what that cost is at 4 Hz: 4 calls per simulated second against the run's wall time without a
callback. The best-of figures are the least disturbed runs of each. A 4 Hz callback's cost is far
below the noise of a busy machine (a few per cent between identical runs); to measure it, make the
calls many (`--set control.f_c_hz=500`: a call every other physics tick) and read the cost per call.
--check LIMIT exits 1 when the noop or law cost at 4 Hz (from the wall times) exceeds LIMIT (0.05:
5 %).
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
    ap.add_argument("--operator", action="store_true",
                    help="also a no-op Python operator callback (every physics tick): way `op`")
    a = ap.parse_args()

    s = clever.load(a.scenario, set=a.set + ["expect=[]"])
    ways = {"none": None, "noop": noop, "law": law}
    if a.operator:
        ways["op"] = "operator"
    walls = {k: [] for k in ways}
    cpus = {k: [] for k in ways}
    calls = {}
    sim_time_s = 0.0
    with tempfile.TemporaryDirectory(prefix="clever_pybench_") as tmp:
        names = list(ways)
        for i in range(a.repeats):
            # Each round starts with another way: a position in the round that costs (the first run
            # after a pause, say) is shared out.
            for name in names[i % len(names):] + names[:i % len(names)]:
                fn = ways[name]
                counter = [0]

                def counted(inp, out, fn=fn, counter=counter):
                    counter[0] += 1
                    fn(inp, out)

                def operator(tick, obs, wrench_W, counter=counter):
                    counter[0] += 1

                hooks = {}
                if fn == "operator":
                    hooks["operator"] = operator
                elif fn:
                    hooks["controller"] = counted
                cpu0 = time.process_time()
                r = clever.run(s, out_dir=os.path.join(tmp, name), write_outputs=not a.no_outputs, **hooks)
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
            if name != "none" and calls[name]:
                line += f"  ratio best {best / base_best:.4f}  median {median / base_median:.4f}"
                per_call = (best - base_best) / calls[name]
                # What the same call costs a run at 4 Hz: 4 calls per simulated second against the
                # run's own wall time per simulated second.
                at_4hz = per_call * 4.0 * sim_time_s / base_best
                line += f"  per call (best) {per_call * 1e6:+.1f} us  at 4 Hz {100 * at_4hz:+.3f} %"
                if what == "wall" and a.check is not None and name != "op" and at_4hz > a.check:
                    failed = True
                    line += f"  > {100 * a.check:g} %: FAIL"
            print(line)
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
