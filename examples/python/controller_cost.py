"""The cost per step of a controller written in Python against the same law in C++: the paper's
Test 2 (the 2-VSC sampled at every step, h = 1e-4 s) run with the built-in `vsc2` and with the
Python 2-VSC of vsc2_law.py, alternately, `--reps` times each; prints the median wall time per
step of each and their difference, the cost of the Python law per call (docs/python.md).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/controller_cost.py [--reps 5] [--t-end 2]

Run from the top of the source tree. The figures are wall times: on a loaded machine they are
larger and vary more (the script prints the load average).
"""

import argparse
import os
import statistics
import sys
import tomllib

import vsclab

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from vsc2_law import Vsc2  # noqa: E402


def test2(controller, t_end_s):
    """The paper study's Test 2 alone, with `controller` (a dict) as its law."""
    with open(os.path.join("studies", "paper.toml"), "rb") as f:
        d = tomllib.load(f)
    d = {"study": d["study"], "defaults": d["defaults"],
         "run": [r for r in d["run"] if r["name"] == "test2"]}
    d["defaults"]["controller"] = controller
    d["defaults"]["t_end_s"] = t_end_s
    d["defaults"]["t_eval_start_s"] = 0.0
    return vsclab.Study.from_dict(d)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--reps", type=int, default=5, help="repetitions of each law (default 5)")
    ap.add_argument("--t-end", type=float, default=2.0, help="simulated time [s] (default 2)")
    a = ap.parse_args()
    vsclab.register_controller("py_vsc2", Vsc2)
    studies = {"C++ vsc2": test2({"type": "vsc2", "V": 3000.0, "beta": 0.9}, a.t_end),
               "Python py_vsc2": test2({"type": "py_vsc2", "V": 3000.0, "beta": 0.9}, a.t_end)}
    per_step = {k: [] for k in studies}
    for _ in range(a.reps):
        for name, study in studies.items():  # alternating, so that both see the same load
            r = study.run(jobs=1)["test2"]
            per_step[name].append(r.wall_time_s / r.steps)
    print(f"paper Test 2, t_end = {a.t_end} s, h = 1e-4 s, the law sampled at every step; "
          f"median of {a.reps} alternating runs each; load average "
          + " ".join(f"{v:.2f}" for v in os.getloadavg()))
    med = {k: statistics.median(v) for k, v in per_step.items()}
    for name, v in med.items():
        print(f"  {name:<16} {v * 1e6:8.3f} us per step  (runs: "
              + ", ".join(f"{x * 1e6:.3f}" for x in per_step[name]) + ")")
    print(f"  Python law cost  {(med['Python py_vsc2'] - med['C++ vsc2']) * 1e6:8.3f} us per "
          f"call more than C++ ({med['Python py_vsc2'] / med['C++ vsc2']:.1f} x the C++ run)")


if __name__ == "__main__":
    main()
