"""Stepping: a Python control law called at every control tick reads the plant's readings and
drives the arm and the platform (RunOptions::on_control underneath)."""
import math

import numpy as np
import pytest

import clever

QUIET = ["duration_s=2", "platform_script=[]", "arm_script=[]", "operator.segments=[]", "expect=[]"]


@pytest.fixture
def quiet_demo(scenario_file):
    """demo_push cut to 2 s with nothing scripted: what moves is what the Python law commands."""
    return clever.load(scenario_file("demo_push"), set=QUIET)


def test_the_callback_sees_every_control_tick_and_the_readings(quiet_demo):
    seen = []

    def law(inp, out):
        assert isinstance(inp, clever.ControlInput) and isinstance(out, clever.ControlOutput)
        seen.append((inp.tick, inp.t_s, inp.odometry.copy(), inp.ft.copy(), inp.q.copy()))

    r = clever.run(quiet_demo, controller=law, write_outputs=False)
    assert r.summary["complete"]
    assert [s[0] for s in seen] == [250 * i for i in range(8)]
    assert [s[1] for s in seen] == pytest.approx([0.25 * i for i in range(8)])
    tick, t, odometry, ft, q = seen[-1]
    assert odometry.shape == (3,) and ft.shape == (6,) and q.shape == (7,)
    # The gripper's weight hangs on the sensor: a reading of some newtons, not nothing.
    assert np.linalg.norm(ft[:3]) > 1.0


def test_every_n_calls_the_law_at_every_nth_control_tick(quiet_demo):
    ticks = []
    clever.run(quiet_demo, controller=lambda inp, out: ticks.append(inp.tick), every=3,
               write_outputs=False)
    assert ticks == [0, 750, 1500]


def test_a_python_platform_command_drives_the_platform(quiet_demo):
    poses = []

    def drive(inp, out):
        poses.append(inp.odometry.copy())
        out.v_lin_mps = 0.2
        out.v_rot_radps = 0.0

    r = clever.run(quiet_demo, controller=drive)
    travelled = math.hypot(*(poses[-1][:2] - poses[0][:2]))
    # 0.2 m/s from t = 0 to the last reading at 1.75 s: 0.35 m (measured 0.35012; the same bound
    # as tests/runner/on_control_test.cc).
    assert travelled == pytest.approx(0.35, abs=0.002)
    # The command is what the trajectory logs (after the limits: 0.2 m/s is inside them).
    np.testing.assert_allclose(r.trajectory["v_lin"][1:], 0.2)


def test_a_python_arm_goal_moves_the_arm(quiet_demo):
    state = {}

    def move(inp, out):
        if "q0" not in state:
            state["q0"] = inp.q.copy()
        state["q"] = inp.q.copy()
        goal = state["q0"].copy()
        goal[0] += 0.1
        out.q_goal = goal

    clever.run(quiet_demo, controller=move, write_outputs=False)
    dq = state["q"] - state["q0"]
    assert dq[0] == pytest.approx(0.1, abs=1e-9)  # measured to 1e-15
    np.testing.assert_allclose(dq[1:], 0.0, atol=1e-9)


def test_the_controllers_output_is_what_the_trajectory_logs(scenario_file):
    s = clever.load(scenario_file("zigzag_shunting"), set=["duration_s=2", "expect=[]"])
    modes, kappas = [], []

    def watch(inp, out):
        modes.append(out.mode)
        kappas.append(out.kappa)
        assert out.user_P.shape == (6,) and out.tcp_goal_W.shape == (3,) and out.pref_W.shape == (2,)

    r = clever.run(s, controller=watch)
    # Row i (t = i / f_c) holds the output of control tick i - 1 (the row at t = 0 is the initial one).
    np.testing.assert_array_equal(modes, r.trajectory["mode"][1:])
    np.testing.assert_array_equal(kappas, r.trajectory["kappa"][1:])


def test_an_exception_in_the_law_is_raised_after_the_run(quiet_demo):
    calls = []

    def broken(inp, out):
        calls.append(inp.tick)
        if inp.tick == 500:
            raise RuntimeError("my law broke")

    with pytest.raises(RuntimeError, match="my law broke"):
        clever.run(quiet_demo, controller=broken, write_outputs=False)
    assert calls == [0, 250, 500]  # no call after the one that raised


def test_a_bad_arm_goal_is_a_type_error(quiet_demo):
    def bad(inp, out):
        out.q_goal = [0.0, 1.0]  # seven joints expected

    with pytest.raises(TypeError):
        clever.run(quiet_demo, controller=bad, write_outputs=False)


# --- tick by tick: a Python operator model writes the hand's wrench (RunOptions::on_operator) ---


def test_the_operator_callback_is_called_at_every_physics_tick(scenario_file):
    s = clever.load(scenario_file("demo_push"), set=[
        "duration_s=0.5", "platform_script=[]", "arm_script=[]", "expect=[]",
        "operator.tremor.force_std_N=0", "operator.tremor.torque_std_Nm=0",
        "operator.segments=[{start_s: 0.1, duration_s: 0.2, frame: world, shape: constant, force_N: [0, 7, 0]}]"])
    ticks, forces = [], []

    def watch(tick, obs, wrench_W):
        assert isinstance(obs, clever.OperatorObservation)
        assert obs.p_tcp_W.shape == (3,) and obs.R_W_tcp.shape == (3, 3) and obs.platform_W.shape == (3,)
        ticks.append(tick)
        forces.append(wrench_W[:3].copy())
        return None  # the scenario's wrench stays

    clever.run(s, operator=watch, write_outputs=False)
    assert ticks == list(range(500))
    f = np.array(forces)
    np.testing.assert_array_equal(f[100:300], np.tile([0.0, 7.0, 0.0], (200, 1)))  # ticks [100, 300)
    np.testing.assert_array_equal(f[:100], 0.0)


def test_a_python_operator_pushes_the_robot_and_the_log_says_so(quiet_demo):
    def push(tick, obs, wrench_W):
        return [0.0, 20.0, 0.0, 0.0, 0.0, 0.0] if 500 <= tick < 1500 else None

    r = clever.run(quiet_demo, operator=push)
    assert r.summary["metrics"]["operator_max_force_N"] == pytest.approx(20.0, abs=1e-9)
    t, op_force = r.trajectory["t"], np.hypot(r.trajectory["op_fx"], r.trajectory["op_fy"])
    inside = (t > 0.5) & (t < 1.5)
    np.testing.assert_allclose(op_force[inside], 20.0, atol=1e-9)  # in P, still 20 N
    np.testing.assert_array_equal(op_force[t < 0.5], 0.0)


def test_an_operator_and_a_controller_together(quiet_demo):
    """The two hooks at once: a Python worker pushes sideways, a Python law follows with the
    platform's rotation (a toy admittance on the estimated user force)."""
    def push(tick, obs, wrench_W):
        return [0.0, 15.0, 0.0, 0.0, 0.0, 0.0] if tick >= 250 else None

    rates = []

    def follow(inp, out):
        out.v_rot_radps = 0.02 * out.user_P[1]
        rates.append(out.v_rot_radps)

    r = clever.run(quiet_demo, controller=follow, operator=push, write_outputs=False)
    assert r.summary["complete"]
    assert rates[0] == pytest.approx(0.0, abs=0.02)  # before the push: the estimate is near zero
    assert abs(rates[-1]) > 0.1  # 15 N seen by the estimate turns the platform


def test_a_bad_operator_wrench_is_a_type_error(quiet_demo):
    with pytest.raises(TypeError):
        clever.run(quiet_demo, operator=lambda tick, obs, w: [1.0, 2.0], write_outputs=False)
