"""clever from Python: load a scenario (a file or a dict), run it, read its trajectory and summary,
and drive the plant with a Python control law at every control tick (docs/python.md).

    import clever
    s = clever.load("scenarios/zigzag_shunting.yaml", set=["duration_s=5"])
    r = clever.run(s)
    r.summary["passed"], r.trajectory["tcp_x"], r.dataframe()

Loading is the C++ loader itself, as strict as `clever run`: a bad key, type or bound raises
clever.InputError with .file, .line and .key.
"""
import csv
import json
import os
import shutil
import tempfile

import numpy as np

from . import _clever

__all__ = [
    "InputError",
    "RunError",
    "Scenario",
    "Result",
    "ControlInput",
    "ControlOutput",
    "OperatorObservation",
    "load",
    "run",
    "data_dir",
    "scenario_path",
]

ControlInput = _clever.ControlInput
ControlOutput = _clever.ControlOutput
OperatorObservation = _clever.OperatorObservation


class InputError(ValueError):
    """A bad scenario input: the message is the CLI's ("file:line: key: message"); .file, .line
    (1-based, 0 when unknown) and .key (the key path, "" when none) say where."""

    def __init__(self, message, file="", line=0, key=""):
        super().__init__(message)
        self.file = file
        self.line = line
        self.key = key


class RunError(RuntimeError):
    """A run that cannot go on (the CLI's exit code 1)."""


def data_dir():
    """The directory holding the shipped `models/` and `scenarios/`: $CLEVER_DATA_DIR when set, else
    the source tree this package was built from (BUILD/share/clever, or the checkout of python/).
    Raises FileNotFoundError naming the directories tried."""
    env = os.environ.get("CLEVER_DATA_DIR", "")
    here = os.path.dirname(os.path.abspath(__file__))
    tried = [env] if env else []
    tried += [
        os.path.join(here, "data"),  # an installed package (setup.py copies them)
        os.path.normpath(os.path.join(here, "..", "..", "share", "clever")),  # BUILD/python/clever
        os.path.normpath(os.path.join(here, "..", "..")),  # the checkout's python/clever
    ]
    for d in tried:
        if os.path.isdir(os.path.join(d, "models")) and os.path.isdir(os.path.join(d, "scenarios")):
            return d
    raise FileNotFoundError("no clever data directory (models/, scenarios/) in: " + ", ".join(tried))


def scenario_path(name):
    """The path of a shipped scenario: scenario_path("zigzag_shunting")."""
    return os.path.join(data_dir(), "scenarios", name if name.endswith(".yaml") else name + ".yaml")


def _sets(set):
    if set is None:
        return []
    if isinstance(set, str):
        return [set]
    if isinstance(set, dict):
        return [f"{k}={_yaml_value(v)}" for k, v in set.items()]
    return [str(s) for s in set]


def _yaml_value(v):
    """A Python value as `--set` text (JSON is YAML)."""
    if isinstance(v, str):
        return v
    return json.dumps(v)


class Scenario:
    """A scenario loaded and checked by the C++ loader. Build one with clever.load(path) or
    Scenario.from_dict(d); read-only attributes: name, description, duration_s, timestep_s, seed,
    f_c_hz, source_file, model_path; resolved_yaml() is what scenario.resolved.yaml holds."""

    def __init__(self, native, text=None):
        self._native = native
        self.text = text  # the JSON text a from_dict scenario was loaded from (lines of errors)

    @classmethod
    def from_dict(cls, d, base_dir=None, set=None, source_name="<dict>"):
        """Loads the dict as the scenario file it would be: it is written out as JSON (one key per
        line, so an error's .line points into `Scenario.dict_text(d)`) and goes through the same
        strict loader as a file. A relative `model` is resolved against base_dir (default: the
        shipped data's `scenarios/`, as for a shipped scenario file)."""
        if not isinstance(d, dict):
            raise TypeError(f"a scenario is a dict, got {type(d).__name__}")
        text = cls.dict_text(d)
        if base_dir is None:
            base_dir = os.path.join(data_dir(), "scenarios")
        return cls(_clever.load_text(text, source_name, os.fspath(base_dir), _sets(set)), text)

    @staticmethod
    def dict_text(d):
        return json.dumps(d, indent=2, sort_keys=False) + "\n"

    def __getattr__(self, name):
        return getattr(self._native, name)

    def resolved_yaml(self):
        return self._native.resolved_yaml()

    def __repr__(self):
        return f"clever.Scenario({self.name!r}, duration_s={self.duration_s})"


def load(path, set=None):
    """Loads a scenario file and applies the overrides as `clever run --set` does: a list of
    "key.path=value" strings, or a dict {key.path: value}."""
    return Scenario(_clever.load(os.fspath(path), _sets(set)))


def _read_trajectory(path):
    """trajectory.csv as {column: float64 array}, in the file's column order."""
    with open(path, newline="") as f:
        header = next(csv.reader(f))
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    if data.size == 0:
        data = np.zeros((0, len(header)))
    return {name: data[:, i].copy() for i, name in enumerate(header)}


class Result:
    """What a run gives: .summary (dict: complete, passed, failure, sim_time_s, wall_time_s, steps,
    metrics, expectations, skipped_expectations, warnings), .trajectory ({column: numpy array}, the
    rows of trajectory.csv; empty when the run wrote no outputs), .out_dir (None when the outputs
    went to a temporary directory, since removed) and .dataframe() (pandas)."""

    def __init__(self, summary, trajectory, out_dir):
        self.summary = summary
        self.trajectory = trajectory
        self.out_dir = out_dir

    @property
    def passed(self):
        return self.summary["passed"]

    def dataframe(self):
        import pandas  # lazily: pandas is needed only here

        return pandas.DataFrame(self.trajectory, columns=list(self.trajectory))


def run(scenario, out_dir=None, controller=None, every=1, operator=None, write_outputs=True, quiet=True):
    """Runs the scenario (a clever.Scenario or a path) headless and returns a clever.Result.

    out_dir: where trajectory.csv, summary.json, ... go (created); None: a temporary directory,
      read and removed. write_outputs=False writes nothing (no trajectory then; the fastest run).
    controller: None, or a callable controller(inp, out) called at every `every`-th control tick
      (f_c_hz, 4 Hz in the shipped scenarios) after the built-in controllers and skills: it reads
      inp (clever.ControlInput: tick, t_s, odometry [x, y, phi], ft [fx fy fz tx ty tz] in S, q,
      q_goal_prev, gripper_opening_m) and what the controllers produced (out: tcp_goal_W, pref_W,
      user_P, kappa, mode, support), and may set out.q_goal (7 joints, rad), out.v_lin_mps and
      out.v_rot_radps, which the arm bridge and the platform (through its velocity limits) then
      take. Both objects are valid only during the call.
    operator: None, or a callable operator(tick, obs, wrench_W) called at every physics tick (tick by
      tick), after the scenario's own operator and before the step: obs (clever.OperatorObservation:
      p_tcp_W, R_W_tcp, v_tcp_W, w_tcp_W, platform_W [x, y, phi], ground truth) is what an operator
      sees, wrench_W [fx fy fz mx my mz] what the scenario's operator applies at the TCP (force in W,
      moment in W about the TCP). It returns None (that wrench stays) or six numbers that replace
      it; the op_* columns and the operator metrics report what was applied.
    An exception in a callback ends the calls of both and is raised again when the run returns (the
    run itself goes on to its end without them).
    """
    if not isinstance(scenario, Scenario):
        scenario = load(scenario)
    temporary = None
    if write_outputs and out_dir is None:
        temporary = tempfile.mkdtemp(prefix="clever_run_")
        target = temporary
    else:
        target = os.fspath(out_dir) if out_dir is not None else ""
    try:
        summary = _clever.run(scenario._native, target, write_outputs, quiet, controller, every, operator)
        trajectory = {}
        if write_outputs:
            for name in ("trajectory.csv", "trajectory.partial.csv"):
                path = os.path.join(target, name)
                if os.path.exists(path):
                    trajectory = _read_trajectory(path)
                    break
    finally:
        if temporary:
            shutil.rmtree(temporary, ignore_errors=True)
    return Result(summary, trajectory, None if temporary else (target or None))
