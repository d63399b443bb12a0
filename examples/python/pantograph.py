# %% [markdown]
# # The pantograph from Python
#
# Test 2 of Allotta, Pisano, Pugi, Usai, "VSC of a servo-actuated ATR90-type pantograph"
# (Section III): contact-force regulation at 100 N while the train accelerates to 350 km/h in
# 10 s. The generalized sub-optimal 2-VSC (eq. 16, through an integrator and the pre-filter of
# eq. 19) against a first-order SMC, both driving the wire actuator (eq. 6). We run both, plot
# them with matplotlib, predict their chattering, and tune one gain with a small budget.
# (`examples/python/pantograph.py` is this notebook as a script; docs/python.md is the guide.)

# %%
import matplotlib.pyplot as plt  # CI runs this with MPLBACKEND=Agg (no display)

import vsclab

# %% [markdown]
# ## The study, as a dict of the study file's schema
# Every key is validated as in a study file (`vsclab.describe("vsc2")` lists a law's keys).

# %%
chain = {"actuator": {"type": "second_order", "omega_n_rad_s": 508.0354, "zeta": 0.1772,
                      "gain": 1.0}}
study = {
    "study": {"name": "pantograph_test2"},
    "defaults": {"t_end_s": 10.0, "step_s": 1e-4, "stepper": "rk4", "reference": 100.0,
                 "t_eval_start_s": 2.0, "decimation": 10, "plant": {"type": "pantograph"},
                 "saturation": {"upper": 0.0}},
    "run": [
        {"name": "vsc2", "description": "2-VSC -> integrator -> pre-filter -> wire actuator",
         "filters": [{"type": "integrator"}, {"type": "first_order_lag", "tau_s": 0.1}],
         "controller": {"type": "vsc2", "V": 3000.0, "beta": 0.9}, **chain},
        {"name": "smc1", "description": "first-order SMC -> wire actuator",
         "controller": {"type": "smc1", "K": 10.0, "phi": 3.0, "u0": -40.0}, **chain},
    ],
    "analysis": {"bode_points": 0},
}
results = vsclab.Study.from_dict(study).run(jobs=2)
for name, r in results.runs.items():
    print(f"{name:5}  max|e| = {r.metrics['max_abs_error']:.3f} N  "
          f"rms = {r.metrics['rms_error']:.3f} N  "
          f"contact loss = {r.metrics['contact_loss_fraction']:.3f}")

# %% [markdown]
# ## Contact force and command
# `result.plot("y", "reference", "command")`: one panel per signal, the reference with `y`.

# %%
for r in results:
    r.plot("y", "reference", "command")
fig, ax = plt.subplots(figsize=(8, 3))
for r in results:
    ax.plot(r.t, r["y"] - r["reference"], label=r.name)
ax.set_xlabel("t [s]")
ax.set_ylabel("error [N]")
ax.set_ylim(-5, 5)
ax.legend()

# %% [markdown]
# ## Predicted chattering
# The describing-function analysis of `vsclab analyze` (harmonic balance, LPRS, exact sampled
# orbits) beside the chattering each run shows.

# %%
analysis = vsclab.Study.from_dict(study).analyze(jobs=2)
for name, a in analysis.items():
    if a["skipped"]:
        print(f"{name}: not analysed ({a['skipped']})")
        continue
    sim = a["simulated"]
    print(f"{name}: simulated chattering {sim['chatter_frequency_hz']:.1f} Hz")
    for p in a["predictions"]:
        print(f"   {p['method']:18} {p['frequency_hz']:8.1f} Hz  sigma amplitude "
              f"{p['sigma_amplitude']:.4g}  {p['stability']}")

# %% [markdown]
# ## Tuning one gain, with a small budget
# The SMC's gain K over two random train speeds (a sweep of 5 s runs): random search, 4
# designs. A real tuning uses more scenarios and a larger budget (docs/tuning.md).

# %%
tuning = dict(study)
tuning["defaults"] = dict(study["defaults"], t_end_s=5.0,
                          plant={"type": "pantograph", "t_ramp_s": 0.0})
tuning["run"] = [study["run"][1]]
tuning["sweep"] = [{"name": "train", "bases": ["smc1"], "draws": 2, "signals": False,
                    "random": {"plant.v_max_m_s": {"uniform": [50.0, 97.0]}}}]
tuning["tune"] = [{"name": "K", "training": "train",
                   "variables": [{"key": "controller.K", "min": 2.0, "max": 50.0,
                                  "scale": "log"}],
                   "objective": {"metric": "max_abs_error", "statistic": "max"},
                   "optimizer": "random", "budget": 4, "batch": 2, "seed": 1}]
del tuning["analysis"]


def progress(tune, done, total, best):
    print(f"tune {tune}: {done}/{total} evaluations, best {best:.4g}")


(tuned,) = vsclab.Study.from_dict(tuning).tune(jobs=2, progress=progress)
print(f"K = {tuned['best'][0]:.4g}: worst max|e| {tuned['objective']:.4g} N over the scenarios")
