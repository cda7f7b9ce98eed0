// The `_clever` extension module: the scenario loader and the runner, for the `clever` package
// (python/clever/__init__.py), which is the documented interface (docs/python.md).
#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <Eigen/Core>
#include <cstdint>
#include <exception>
#include <string>
#include <utility>
#include <vector>

#include "clever/core/error.h"
#include "clever/operator/observation.h"
#include "clever/runner/control_io.h"
#include "clever/runner/runner.h"
#include "clever/scenario/scenario.h"
#include "clever/scenario/scenario_loader.h"

namespace py = pybind11;

namespace clever::python {
namespace {

using Vector6 = Eigen::Matrix<double, 6, 1>;

Vector6 Stack(const Wrench& w) {
  Vector6 v;
  v << w.force_N, w.torque_Nm;
  return v;
}

const char* OpName(scenario::CompareOp op) {
  switch (op) {
    case scenario::CompareOp::kGreater:
      return "gt";
    case scenario::CompareOp::kGreaterEqual:
      return "ge";
    case scenario::CompareOp::kLess:
      return "lt";
    case scenario::CompareOp::kLessEqual:
      return "le";
    case scenario::CompareOp::kNear:
      return "near";
  }
  return "?";
}

py::dict ExpectationDict(const scenario::Expectation& e) {
  py::dict d;
  d["metric"] = e.metric;
  d["op"] = OpName(e.op);
  d["value"] = e.value;
  d["tolerance"] = e.tolerance;
  return d;
}

/// The run's result as the summary dict of the Python API (the fields of summary.json that the
/// RunResult holds).
py::dict SummaryDict(const scenario::Scenario& s, const runner::RunResult& r) {
  py::dict d;
  d["scenario"] = s.name;
  d["seed"] = s.seed;
  d["complete"] = r.complete;
  d["passed"] = r.passed;
  d["failure"] = r.failure;
  d["sim_time_s"] = r.sim_time_s;
  d["wall_time_s"] = r.wall_time_s;
  d["steps"] = r.steps;
  d["metrics"] = r.metrics;
  py::list expectations;
  for (const auto& e : r.expectations) {
    py::dict x = ExpectationDict(e.expectation);
    x["measured"] = e.value;
    x["found"] = e.found;
    x["passed"] = e.passed;
    expectations.append(x);
  }
  d["expectations"] = expectations;
  py::list skipped;
  for (const auto& e : r.skipped_expectations) skipped.append(ExpectationDict(e));
  d["skipped_expectations"] = skipped;
  d["skipped_reason"] = r.skipped_reason;
  d["warnings"] = r.warnings;
  return d;
}

/// Runs `s`; `on_control`, when not None, is called at every `every`-th control tick with the
/// ControlInput and the ControlOutput (valid only during the call). The GIL is released while the
/// simulation runs and taken for each call.
py::dict RunScenario(const scenario::Scenario& s, const std::string& out_dir, bool write_outputs,
                     bool quiet, const py::object& on_control, std::int64_t every,
                     const py::object& on_operator) {
  if (every < 1) throw py::value_error("every must be at least 1, got " + std::to_string(every));
  runner::RunOptions o;
  o.out_dir = out_dir;
  o.write_outputs = write_outputs;
  o.quiet = quiet;
  std::exception_ptr callback_error;
  std::int64_t control_ticks_seen = 0;
  bool stop = false;
  if (!on_control.is_none()) {
    o.on_control = [&](const runner::ControlInput& in, runner::ControlOutput& out) {
      if (stop || control_ticks_seen++ % every != 0) return;
      py::gil_scoped_acquire gil;
      try {
        on_control(py::cast(&in, py::return_value_policy::reference),
                   py::cast(&out, py::return_value_policy::reference));
      } catch (...) {
        // Kept for after the run: the loop is not built to unwind through; no later call.
        callback_error = std::current_exception();
        stop = true;
      }
    };
  }
  if (!on_operator.is_none()) {
    // `on_operator(tick, obs, wrench_W)` returns None (the scenario's wrench stays) or six numbers,
    // force then moment, in W about the TCP.
    o.on_operator = [&](std::int64_t tick, const op::Observation& obs, Wrench& hand_W) {
      if (stop) return;
      py::gil_scoped_acquire gil;
      try {
        const py::object w =
            on_operator(tick, py::cast(&obs, py::return_value_policy::reference), Stack(hand_W));
        if (w.is_none()) return;
        Vector6 v;
        try {
          v = w.cast<Vector6>();
        } catch (const py::cast_error&) {
          throw py::type_error("the operator callback returned " +
                               std::string(py::str(py::repr(w))) +
                               ": None or six numbers (force, moment) are expected");
        }
        hand_W.force_N = v.head<3>();
        hand_W.torque_Nm = v.tail<3>();
      } catch (...) {
        callback_error = std::current_exception();
        stop = true;
      }
    };
  }
  runner::RunResult r;
  {
    py::gil_scoped_release release;
    r = runner::Run(s, o);
  }
  if (callback_error) std::rethrow_exception(callback_error);
  return SummaryDict(s, r);
}

}  // namespace
}  // namespace clever::python

PYBIND11_MODULE(_clever, m) {
  using clever::runner::ArmVector;
  using clever::runner::ControlInput;
  using clever::runner::ControlOutput;
  using clever::scenario::Scenario;
  namespace cp = clever::python;
  m.doc() = "clever's scenario loader and runner (use the `clever` package)";

  // clever::InputError becomes clever.InputError (python/clever/__init__.py) with file, line, key;
  // clever::RunError becomes clever.RunError. The translator's type is pybind11's
  // void (*)(std::exception_ptr): the parameter cannot be a reference.
  // NOLINTNEXTLINE(performance-unnecessary-value-param)
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const clever::InputError& e) {
      const py::object cls = py::module_::import("clever").attr("InputError");
      const py::object err = cls(std::string(e.what()), e.file(), e.line(), e.key());
      PyErr_SetObject(cls.ptr(), err.ptr());
    } catch (const clever::RunError& e) {
      const py::object cls = py::module_::import("clever").attr("RunError");
      PyErr_SetObject(cls.ptr(), cls(std::string(e.what())).ptr());
    }
  });

  py::class_<Scenario>(m, "Scenario", "A loaded, checked scenario (immutable from Python)")
      .def_readonly("name", &Scenario::name)
      .def_readonly("description", &Scenario::description)
      .def_readonly("source_file", &Scenario::source_file)
      .def_readonly("model_path", &Scenario::model_path)
      .def_readonly("duration_s", &Scenario::duration_s)
      .def_readonly("timestep_s", &Scenario::timestep_s)
      .def_readonly("seed", &Scenario::seed)
      .def_property_readonly("f_c_hz", [](const Scenario& s) { return s.control.f_c_hz; })
      .def("resolved_yaml", &clever::scenario::ToResolvedYaml,
           "The scenario after defaults and overrides, as scenario.resolved.yaml holds it");

  m.def("load", &clever::scenario::LoadScenario, py::arg("path"), py::arg("overrides"),
        "LoadScenario: the file, then the `--set key.path=value` overrides");
  m.def("load_text", &clever::scenario::LoadScenarioText, py::arg("text"), py::arg("source_name"),
        py::arg("base_dir"), py::arg("overrides"),
        "LoadScenarioText: YAML or JSON text, errors naming source_name");

  py::class_<ControlInput>(m, "ControlInput",
                           "The readings of one control tick (valid only during the callback)")
      .def_readonly("tick", &ControlInput::tick)
      .def_readonly("t_s", &ControlInput::t_s)
      .def_property_readonly("odometry",
                             [](const ControlInput& in) {
                               return Eigen::Vector3d(in.p_W.x_m, in.p_W.y_m, in.p_W.phi_rad);
                             })
      .def_property_readonly("ft", [](const ControlInput& in) { return cp::Stack(in.ft_S); })
      .def_property_readonly("q", [](const ControlInput& in) { return ArmVector(in.q); })
      .def_property_readonly("q_goal_prev",
                             [](const ControlInput& in) { return ArmVector(in.q_goal_prev); })
      .def_readonly("gripper_opening_m", &ControlInput::gripper_opening_m);

  py::class_<ControlOutput>(m, "ControlOutput",
                            "What the controllers produced this control tick; q_goal, v_lin_mps "
                            "and v_rot_radps may be rewritten (valid only during the callback)")
      .def_property(
          "q_goal", [](const ControlOutput& o) { return ArmVector(o.q_goal); },
          [](ControlOutput& o, const ArmVector& q) { o.q_goal = q; })
      .def_readwrite("v_lin_mps", &ControlOutput::v_lin_mps)
      .def_readwrite("v_rot_radps", &ControlOutput::v_rot_radps)
      .def_property_readonly("tcp_goal_W",
                             [](const ControlOutput& o) { return Eigen::Vector3d(o.tcp_goal_W); })
      .def_property_readonly("pref_W",
                             [](const ControlOutput& o) { return Eigen::Vector2d(o.pref_W); })
      .def_property_readonly("user_P", [](const ControlOutput& o) { return cp::Stack(o.user_P); })
      .def_readonly("kappa", &ControlOutput::kappa)
      .def_property_readonly("mode",
                             [](const ControlOutput& o) { return static_cast<int>(o.mode); })
      .def_readonly("support", &ControlOutput::support);

  py::class_<clever::op::Observation>(
      m, "OperatorObservation",
      "What the operator sees at a physics tick, ground truth (valid only during the callback)")
      .def_property_readonly(
          "p_tcp_W", [](const clever::op::Observation& o) { return Eigen::Vector3d(o.X_W_tcp.p); })
      .def_property_readonly(
          "R_W_tcp", [](const clever::op::Observation& o) { return Eigen::Matrix3d(o.X_W_tcp.R); })
      .def_property_readonly(
          "v_tcp_W", [](const clever::op::Observation& o) { return Eigen::Vector3d(o.v_tcp_W); })
      .def_property_readonly(
          "w_tcp_W", [](const clever::op::Observation& o) { return Eigen::Vector3d(o.w_tcp_W); })
      .def_property_readonly("platform_W", [](const clever::op::Observation& o) {
        return Eigen::Vector3d(o.platform_W.x_m, o.platform_W.y_m, o.platform_W.phi_rad);
      });

  m.def("run", &cp::RunScenario, py::arg("scenario"), py::arg("out_dir"), py::arg("write_outputs"),
        py::arg("quiet"), py::arg("on_control"), py::arg("every"), py::arg("on_operator"),
        "Runs the scenario; returns the summary dict");
}
