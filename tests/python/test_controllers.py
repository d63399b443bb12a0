"""Controllers written in Python (docs/python.md, "Controllers in Python"): a Python 2-VSC
reproduces the C++ one on the paper's Test 2, registration and its scope, bad input, an
exception raised by the law, a sweep on two threads and on the lane path, continuous states."""

import math
import os
import sys
import tomllib

import numpy as np
import pytest

import vsclab
from conftest import ROOT, cli

sys.path.insert(0, os.path.join(ROOT, "examples", "python"))
from vsc2_law import Vsc2  # noqa: E402 (the worked example of docs/python.md)


class Pi(vsclab.Controller):
    """PI on the measurement, returning its command; its integral is a continuous state"""
    schema = {"kp": 300.0, "ki": 2000.0}

    def __init__(self, kp, ki):
        super().__init__(num_states=1, state_names=["integral"])
        self.kp, self.ki = kp, ki

    def sample(self, s, m, x, u):
        return self.kp * (s.reference[0] - s.measured[0]) + self.ki * x[0]

    def derivatives(self, t, x, measured, reference, u, dx):
        dx[0] = reference[0] - measured[0]


@pytest.fixture
def registered():
    """Registers the laws above for one test, and removes them after it."""
    vsclab.register_controller("py_vsc2", Vsc2)
    vsclab.register_controller("py_pi", Pi)
    yield
    for name in vsclab.registered_controllers():
        vsclab.unregister_controller(name)


def paper_test2(controller, t_end_s=None):
    """The paper study's Test 2 alone, with `controller` in place of the 2-VSC."""
    with open(os.path.join(ROOT, "studies", "paper.toml"), "rb") as f:
        d = tomllib.load(f)
    d = {"study": d["study"], "defaults": d["defaults"],
         "run": [r for r in d["run"] if r["name"] == "test2"]}
    d["defaults"]["controller"] = controller
    if t_end_s:
        d["defaults"]["t_end_s"] = t_end_s
        d["defaults"]["t_eval_start_s"] = 0.0
    return vsclab.Study.from_dict(d)


def test_a_python_2vsc_reproduces_the_cpp_one_on_test2(registered, paper_py):
    cpp = paper_py["test2"]
    py = paper_test2({"type": "py_vsc2", "V": 3000.0, "beta": 0.9}).run()["test2"]
    assert py.ok and py.columns == cpp.columns and py.data.shape == cpp.data.shape
    np.testing.assert_allclose(py.data, cpp.data, rtol=1e-12, atol=1e-12)
    assert list(py.metrics) == list(cpp.metrics)
    for k, v in cpp.metrics.items():
        w = py.metrics[k]
        assert (math.isnan(v) and math.isnan(w)) or abs(w - v) <= 1e-12 * max(1.0, abs(v)), k
    # the same IEEE operations in the same order: the same bits
    assert np.array_equal(py.data, cpp.data)


def test_registration_is_by_name_for_this_process_only(registered):
    assert "py_vsc2" in vsclab.list("controllers")
    assert "[plug-in python:Vsc2]" in vsclab.list_text("controllers")
    assert "py_vsc2" not in cli("list", "controllers").stdout  # the CLI never sees it
    text = vsclab.describe("py_vsc2")
    assert "the sub-optimal 2-VSC v = -V sgn(e - beta e_M) of eq. (16), in Python" in text
    assert "must be in (0.5, 1)" in text and "slot table (the law acts on sigma)" in text
    with pytest.raises(vsclab.ConfigError, match="already registered from Python"):
        vsclab.register_controller("py_vsc2", Vsc2)
    with pytest.raises(vsclab.ConfigError, match='"vsc2" .* is already registered'):
        vsclab.register_controller("vsc2", Vsc2)  # a built-in name
    study = paper_test2({"type": "py_vsc2"}, t_end_s=0.01)
    vsclab.register_controller("py_vsc2", Pi, replace=True)
    assert "kp" in vsclab.describe("py_vsc2") and "beta" not in vsclab.describe("py_vsc2")
    assert study.run()["test2"].ok  # a loaded study keeps the law it was built with
    assert vsclab.unregister_controller("py_vsc2") and not vsclab.unregister_controller("py_vsc2")
    with pytest.raises(vsclab.ConfigError, match='unknown controller "py_vsc2"'):
        paper_test2({"type": "py_vsc2"}, t_end_s=0.01)


class Checked(vsclab.Controller):
    """checks its parameter itself: a ValueError of the constructor is a ConfigError"""
    schema = {"k": 1.0}

    def __init__(self, k):
        if k < 0:
            raise ValueError(f"k = {k} must be >= 0")
        super().__init__()


def test_bad_parameters_are_config_errors_at_their_key(registered):
    with pytest.raises(vsclab.ConfigError,
                       match=r'<dict>:\d+:\d+: .*unknown key "gain".*allowed keys: .*V, beta'):
        paper_test2({"type": "py_vsc2", "gain": 1.0})
    with pytest.raises(vsclab.ConfigError, match=r"beta = 1.5 must be in \(0.5, 1\)"):
        paper_test2({"type": "py_vsc2", "beta": 1.5})
    vsclab.register_controller("py_checked", Checked)
    try:
        with pytest.raises(vsclab.ConfigError,
                           match=r'<dict>:\d+: run "test2": py_checked \(Python\): k = -1.0 must be '
                                 r">= 0"):
            paper_test2({"type": "py_checked", "k": -1.0})
    finally:
        vsclab.unregister_controller("py_checked")
    with pytest.raises(vsclab.ConfigError, match="num_outputs = 0 must be an integer >= 1"):
        vsclab.Controller(num_outputs=0)
    with pytest.raises(vsclab.ConfigError, match="input = 'error' must be one of"):
        vsclab.Controller(input="error")


class Wrong(vsclab.Controller):
    """returns two commands for one output, or raises at t >= 0.5 s"""
    schema = {"mode": vsclab.Param("size", choices=["size", "raise"])}

    def __init__(self, mode):
        super().__init__()
        self.mode = mode

    def sample(self, s, m, x, u):
        if self.mode == "size":
            return [1.0, 2.0]
        if s.t >= 0.5:
            raise ZeroDivisionError("the law divided by zero")
        u[0] = 0.0


def simulate_wrong(mode, jobs=1):
    return vsclab.Study.from_dict({
        "study": {"name": "wrong"},
        "defaults": {"t_end_s": 1.0, "step_s": 1e-3, "reference": 0.01,
                     "plant": {"type": "mass_spring_damper"},
                     "controller": {"type": "py_wrong", "mode": mode}},
        "run": [{"name": "a"}, {"name": "b"}]}).run(jobs=jobs)


def test_errors_of_the_law_are_python_exceptions_naming_it_and_the_time():
    vsclab.register_controller("py_wrong", Wrong)
    try:
        with pytest.raises(RuntimeError, match=r'controller "py_wrong" \(Python\): sample\(\) at '
                           r"t = 0 s raised ValueError: returned \[1.0, 2.0\] \(a command of 2 "
                           r"value\(s\) or None is expected, the controller has 1 output\(s\)\)"):
            simulate_wrong("size")
        with pytest.raises(RuntimeError, match=r'controller "py_wrong" \(Python\): sample\(\) at '
                           r"t = 0.5 s raised ZeroDivisionError: the law divided by zero") as e:
            simulate_wrong("raise", jobs=2)
        assert isinstance(e.value.__cause__, ZeroDivisionError)
    finally:
        vsclab.unregister_controller("py_wrong")


def test_a_sweep_on_two_threads_and_on_the_lane_path(registered):
    study = {
        "study": {"name": "sweep"},
        "defaults": {"t_end_s": 0.5, "step_s": 1e-4, "reference": 0.01, "record_states": True,
                     "plant": {"type": "mass_spring_damper", "damping_N_s_per_m": 20.0},
                     "controller": {"type": "py_pi", "sample_period_s": 1e-3}},
        "run": [{"name": "base"}],
        "sweep": [{"name": "gain", "bases": ["base"], "signals": False,  # lanes need no signals
                   "grid": {"controller.kp": [100.0, 200.0, 300.0, 400.0, 500.0]}}]}
    serial = vsclab.Study.from_dict(study).run(jobs=1, ensemble=False)
    assert len(serial.runs) == 6 and all(r.ok for r in serial.runs.values())
    assert serial.in_lanes == 0
    for jobs, ensemble in ((2, False), (2, True)):
        r = vsclab.Study.from_dict(study).run(jobs=jobs, ensemble=ensemble)
        # the lane path steps the plants of the cases side by side, and each case's Python law
        # on its own
        assert r.in_lanes == (5 if ensemble else 0)
        assert np.array_equal(r["base"].data, serial["base"].data)
        for name, run in serial.runs.items():
            assert run.metrics and r[name].metrics.keys() == run.metrics.keys(), name
            assert all((math.isnan(v) and math.isnan(r[name].metrics[k])) or
                       r[name].metrics[k] == v for k, v in run.metrics.items()), name
    # derivatives(): the integral, a continuous state, grows by h (r - y_m) over each step
    # h = 1e-4 s, with the measurement (sampled at every step) and the reference held
    base = serial["base"]
    e = base["reference_0"] - base["y_measured_0"]
    np.testing.assert_allclose(np.diff(base["controller.integral"]), 1e-4 * e[:-1], rtol=1e-9,
                               atol=1e-18)
