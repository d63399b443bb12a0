"""The vsclab Python module (docs/python.md): listing, loading, running, errors, sweeps,
simulate, analyze, tune, plots and interruption."""

import csv
import json
import math
import os
import pydoc
import signal
import subprocess
import sys
import textwrap
import time
import tomllib

import numpy as np
import pytest

import vsclab
from conftest import CLI, ROOT, cli


def read_csv(path):
    """A CSV of the CLI: its header and its rows as floats (shortest round-trip text)."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], np.array([[float(x) for x in r] for r in rows[1:]])


def same_number(a, b):
    return (a is None and math.isnan(b)) or a == b


# --- list, describe, help -------------------------------------------------------------------

def test_list_gives_every_kind_and_describe_is_the_cli_text():
    kinds = vsclab.list()
    assert list(kinds) == list(vsclab.KINDS)
    assert "vsc2" in kinds["controllers"] and "pantograph" in kinds["plants"]
    assert vsclab.list("controllers") == kinds["controllers"]
    assert vsclab.list_text() == cli("list").stdout
    for name in ("vsc2", "pantograph", "run"):
        assert vsclab.describe(name) == cli("describe", name).stdout


def test_help_shows_the_describe_schema():
    text = pydoc.render_doc(vsclab.components.controllers.vsc2, renderer=pydoc.plaintext)
    for line in vsclab.describe("vsc2").splitlines():
        assert line.strip() in text
    assert "t_end_s" in pydoc.render_doc(vsclab.components.run, renderer=pydoc.plaintext)


def test_unknown_names_raise_config_error():
    with pytest.raises(vsclab.ConfigError, match='did you mean "vsc2"'):
        vsclab.describe("vsc3")
    with pytest.raises(vsclab.ConfigError, match="unknown kind"):
        vsclab.list("widgets")
    assert issubclass(vsclab.ConfigError, ValueError)


# --- the paper study: the module's arrays and metrics are the CLI's -------------------------

def test_paper_signals_are_the_cli_csv(paper_cli, paper_py):
    for name, run in paper_py.runs.items():
        header, rows = read_csv(paper_cli / f"{name}.csv")
        assert run.columns == header
        assert run.data.dtype == np.float64
        assert np.array_equal(run.data, rows), name
    assert np.array_equal(paper_py["test2"].t, paper_py["test2"]["t"])


def test_paper_metrics_are_the_cli_summary_and_the_committed_report(paper_cli, paper_py):
    with open(paper_cli / "summary.json") as f:
        summary = json.load(f)
    with open(os.path.join(ROOT, "docs", "results", "paper", "summary.json")) as f:
        committed = json.load(f)
    for s in (summary, committed):
        assert [r["name"] for r in s["runs"]] == list(paper_py.runs)
        for r in s["runs"]:
            got = paper_py[r["name"]].metrics
            assert list(got) == list(r["metrics"])
            for k, v in r["metrics"].items():
                assert same_number(v, got[k]), (r["name"], k, v, got[k])
            assert paper_py[r["name"]].steps == r["steps"]
    assert paper_py.ok and paper_py.out is None


# --- out=: the files of `vsclab run --out` --------------------------------------------------

def files_of(folder):
    out = {}
    for d, _, names in os.walk(folder):
        for n in names:
            rel = os.path.relpath(os.path.join(d, n), folder)
            if rel.split(os.sep)[0] != "journal":
                with open(os.path.join(d, n), "rb") as f:
                    out[rel] = f.read()
    return out


def test_run_with_out_writes_the_cli_files(tmp_path):
    cli("run", "studies/msd_pi.toml", "--out", str(tmp_path / "cli"), "--no-plots", "-q")
    cwd = os.getcwd()
    os.chdir(ROOT)
    try:
        res = vsclab.Study.load("studies/msd_pi.toml").run(out=tmp_path / "py", plots=False)
    finally:
        os.chdir(cwd)
    a, b = files_of(tmp_path / "cli"), files_of(tmp_path / "py")
    assert sorted(a) == sorted(b) and "summary.json" in a
    for rel in a:
        assert a[rel] == b[rel], rel
    assert res.out == str(tmp_path / "py")


# --- from_dict and set= go through the loader -----------------------------------------------

def msd_dict():
    with open(os.path.join(ROOT, "studies", "msd_pi.toml"), "rb") as f:
        return tomllib.load(f)


def test_from_dict_is_the_same_study_as_the_file(tmp_path):
    short = ["defaults.t_end_s=0.5"]
    from_file = vsclab.Study.load(os.path.join(ROOT, "studies", "msd_pi.toml"), set=short).run()
    from_dict = vsclab.Study.from_dict(msd_dict(), set=short).run()
    assert list(from_file.runs) == list(from_dict.runs) == ["pi", "pi_sat", "pi_noisy"]
    for name in from_file.runs:
        assert np.array_equal(from_file[name].data, from_dict[name].data)
        assert from_file[name].metrics == pytest.approx(from_dict[name].metrics, rel=0, abs=0,
                                                        nan_ok=True)
        assert from_file[name].t_stop_s == 0.5


def test_bad_input_raises_config_error_naming_key_value_and_rule(tmp_path):
    d = msd_dict()
    d["defaults"]["controller"]["type"] = "pid"
    with pytest.raises(vsclab.ConfigError, match='unknown .*"pid".*pi') as unknown:
        vsclab.Study.from_dict(d)
    # the same message as the file it stands for, but for the name
    path = tmp_path / "same.toml"
    path.write_text(vsclab.Study.dict_to_toml(d))
    with pytest.raises(vsclab.ConfigError) as from_file:
        vsclab.Study.load(path)
    assert str(unknown.value) == str(from_file.value).replace(str(path), "<dict>")

    beta = {"study": {"name": "b"}, "run": [{"name": "r", "t_end_s": 0.1, "step_s": 1e-4,
            "plant": {"type": "pantograph"}, "controller": {"type": "vsc2", "beta": 1.5}}]}
    with pytest.raises(vsclab.ConfigError, match=r"beta = 1\.5 must be in \(0\.5, 1\)") as e:
        vsclab.Study.from_dict(beta)
    assert "<dict>:" in str(e.value)
    with pytest.raises(ValueError, match=r"--set test1.controller.beta=2: .*beta = 2 must be"):
        vsclab.Study.load(os.path.join(ROOT, "studies", "paper.toml"),
                          set=["test1.controller.beta=2"])
    with pytest.raises(vsclab.ConfigError, match=r"run\[0\]\.controller\.K = None"):
        vsclab.Study.from_dict({"run": [{"name": "r", "controller": {"K": None}}]})
    with pytest.raises(vsclab.ConfigError, match="not a list"):
        vsclab.Study.from_dict(["run"])
    with pytest.raises(vsclab.ConfigError, match="colour"):
        vsclab.Study.from_dict({"study": {"name": "x"}, "colour": {}})


# --- simulate --------------------------------------------------------------------------------

def test_simulate_is_the_study_run_it_stands_for():
    keys = dict(msd_dict()["defaults"])  # msd_pi's run "pi" is its [defaults]
    keys.update(t_end_s=0.5, decimation=1)
    r = vsclab.simulate(plant=keys.pop("plant"), controller=keys.pop("controller"),
                        actuator=keys.pop("actuator", "ideal_gain"), name="pi", **keys)
    ref = vsclab.Study.load(os.path.join(ROOT, "studies", "msd_pi.toml"),
                            set=["defaults.t_end_s=0.5", "pi.decimation=1"]).run()["pi"]
    assert r.ok and r.columns == ref.columns and np.array_equal(r.data, ref.data)
    assert r.metrics == pytest.approx(ref.metrics, rel=0, abs=0, nan_ok=True)
    with pytest.raises(vsclab.ConfigError, match="simulate: plant"):
        vsclab.simulate(plant=3, controller="pi")


def test_argument_mistakes_are_named_or_taken_as_meant(tmp_path):
    with pytest.raises(vsclab.ConfigError, match="list_text: unknown kind 'widgets'"):
        vsclab.list_text("widgets")
    study = vsclab.Study.from_dict(msd_dict(), set=["defaults.t_end_s=0.05"])
    for bad in ("x", -1, 2.5, True):
        with pytest.raises(vsclab.ConfigError, match=r"jobs = .* must be None, 0 \(one thread"):
            study.run(jobs=bad)
    # one filter alone is a list of one (not its name's letters)
    one = vsclab.simulate("mass_spring_damper", "pi", filters="first_order_lag", t_end_s=0.05)
    listed = vsclab.simulate("mass_spring_damper", "pi", filters=["first_order_lag"],
                             t_end_s=0.05)
    assert "filter1" in one.columns and np.array_equal(one.data, listed.data)
    with pytest.raises(vsclab.ConfigError, match="tune: progress = 3 must be None or a callable"):
        study.tune(progress=3)
    # a character beyond U+FFFF, and DEL, in a string: TOML text without surrogate escapes
    d = msd_dict()
    d["study"]["description"] = "\u03c3 and \U0001d70e \x7f"
    d["defaults"]["t_end_s"] = 0.05
    vsclab.Study.from_dict(d).run(out=tmp_path / "text", plots=False)
    with open(tmp_path / "text" / "summary.json", encoding="utf-8") as f:
        assert json.load(f)["description"] == "\u03c3 and \U0001d70e \x7f"
    # a study loaded by a relative path is found again after a chdir (run(out=...) reads its
    # file again), and its summary names the file as it was given, as `vsclab run` does
    cwd = os.getcwd()
    os.chdir(ROOT)
    try:
        rel = vsclab.Study.load("studies/msd_pi.toml", set=["defaults.t_end_s=0.05"])
    finally:
        os.chdir(cwd)
    os.chdir(tmp_path)
    try:
        rel.run(out=tmp_path / "rel", plots=False)
    finally:
        os.chdir(cwd)
    with open(tmp_path / "rel" / "summary.json", encoding="utf-8") as f:
        assert json.load(f)["source"] == "studies/msd_pi.toml"


# --- sweeps as tables -------------------------------------------------------------------------

def sweep_study():
    d = msd_dict()
    d["defaults"]["t_end_s"] = 0.3
    d["sweep"] = [{"name": "gain", "bases": ["pi", "pi_sat"], "select": "max_abs_error",
                   "signals": False, "grid": {"controller.kp": [100.0, 300.0, 900.0]}}]
    return vsclab.Study.from_dict(d)


def test_sweep_table_is_the_sweep_csv(tmp_path):
    res = sweep_study().run(out=tmp_path, plots=False)
    table = res.sweeps["gain"]
    a = table.array
    assert len(table) == 6 and a.dtype.names[:4] == ("case", "base", "draw", "controller.kp")
    with open(tmp_path / "sweep_gain.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == len(a) and list(rows[0]) == list(a.dtype.names)
    for row, rec in zip(rows, a):
        for k, v in row.items():
            if a.dtype[k].kind == "f":  # "" for a metric the case lacks, "nan" for NaN
                x = float(v) if v else math.nan
                assert x == rec[k] or (math.isnan(x) and math.isnan(rec[k])), k
            else:
                assert str(rec[k]) == v, k
    assert table.best in a["case"]
    assert not res[a["case"][0]].has_signals
    try:
        import pandas  # noqa: F401
        assert list(table.to_dataframe().columns) == list(a.dtype.names)
    except ImportError:
        assert table.table is table.array


# --- analyze and tune ------------------------------------------------------------------------

def chatter_study():
    return {"study": {"name": "chatter"},
            "run": [{"name": "smc1", "t_end_s": 1.0, "step_s": 1e-4, "t_eval_start_s": 0.5,
                     "reference": 0.01, "plant": {"type": "mass_spring_damper"},
                     "filters": [{"type": "first_order_lag", "tau_s": 0.01}],
                     "controller": {"type": "smc1", "K": 5.0, "u0": 0.0,
                                    "sample_period_s": 1e-3}}],
            "analysis": {"bode_points": 0, "sampled_orbits": False}}


def test_analyze_gives_the_predictions_of_vsclab_analyze(tmp_path):
    study = vsclab.Study.from_dict(chatter_study())
    a = study.analyze(out=tmp_path, plots=False)
    run = a["smc1"]
    assert run["controller"] == "smc1" and run["skipped"] == ""
    with open(tmp_path / "predictions.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == len(run["predictions"]) > 0
    for row, p in zip(rows, run["predictions"]):  # the CSV has 10 significant digits
        assert row["method"] == p["method"]
        assert float(row["frequency_hz"]) == pytest.approx(p["frequency_hz"], rel=1e-9)
    with open(tmp_path / "analysis.json") as f:
        hb = json.load(f)["runs"][0]["harmonic_balance"]
    got = [p for p in run["predictions"] if p["method"] == "harmonic_balance"]
    assert [h["frequency_hz"] for h in hb] == [p["frequency_hz"] for p in got] and got
    assert run["simulated"]["ok"] and run["simulated"]["sigma_frequency_hz"] > 0


def tune_study():
    d = msd_dict()
    d["defaults"]["t_end_s"] = 0.3
    d["run"] = d["run"][:1]
    del d["figure"]
    d["sweep"] = [{"name": "train", "bases": ["pi"], "draws": 2, "signals": False,
                   "random": {"plant.mass_kg": {"uniform_rel": 0.2}}}]
    d["tune"] = [{"name": "kp", "training": "train",
                  "variables": [{"key": "controller.kp", "min": 50.0, "max": 1000.0}],
                  "objective": {"metric": "max_abs_error", "statistic": "max"},
                  "optimizer": "random", "budget": 4, "batch": 2, "seed": 3}]
    return vsclab.Study.from_dict(d)


def test_tune_reports_progress_and_a_tuned_study():
    seen = []
    tunes = tune_study().tune(progress=lambda *a: seen.append(a), plots=False)
    assert [t["name"] for t in tunes] == ["kp"]
    t = tunes[0]
    assert t["evaluations"] == 4 and t["keys"] == ["controller.kp"]
    assert 50.0 <= t["best"][0] <= 1000.0
    assert [s[1] for s in seen] == [2, 4] and all(s[0] == "kp" and s[2] == 4 for s in seen)
    assert seen[-1][3] == t["best_fitness"]
    tuned = vsclab.Study.from_toml(t["tuned_toml"], "tuned.toml")
    assert "pi" in tuned.runs

    def stop(*a):
        raise RuntimeError("enough")
    with pytest.raises(RuntimeError, match="enough"):
        tune_study().tune(progress=stop, plots=False)


# --- plots ----------------------------------------------------------------------------------

def test_plots(tmp_path):
    import matplotlib
    matplotlib.use("Agg")
    r = vsclab.simulate(plant="mass_spring_damper", controller="pi", t_end_s=0.2, step_s=1e-4,
                        reference=0.01)
    axes = r.plot("y_0", "reference_0", "command")  # the mass-spring-damper measures x and v
    assert len(axes) == 2 and axes[0].get_legend_handles_labels()[1] == ["y_0", "reference_0"]
    axes[0].figure.savefig(tmp_path / "run.png")
    table = sweep_study().run().sweeps["gain"]
    ax = table.plot_map("controller.kp", "max_abs_error")
    assert len(ax.get_lines()) == 2
    ax.figure.savefig(tmp_path / "map.png")
    ax = table.plot_box("max_abs_error")
    ax.figure.savefig(tmp_path / "box.png")
    assert all((tmp_path / f).stat().st_size > 1000 for f in ("run.png", "map.png", "box.png"))


# --- Ctrl-C ----------------------------------------------------------------------------------

# A law written in Python (docs/python.md, "Controllers in Python") holds the GIL only while it
# is called: Ctrl-C stops its study as it stops a built-in one's.
PYTHON_LAW = """
class Law(vsclab.Controller):
    def __init__(self):
        super().__init__()
    def sample(self, s, m, x, u):
        u[0] = 300.0 * (s.reference[0] - s.measured[0])
vsclab.register_controller("py_law", Law)
"""


@pytest.mark.parametrize("law", ["pi", "py_law"])
def test_ctrl_c_interrupts_a_long_run_cleanly(tmp_path, law):
    out = tmp_path / "out"
    script = textwrap.dedent(f"""
        import sys, vsclab
        study = vsclab.Study.from_dict({{"study": {{"name": "long"}},
            "defaults": {{"t_end_s": 1000.0, "step_s": 1e-4, "reference": 0.01,
                          "plant": {{"type": "mass_spring_damper"}},
                          "controller": {{"type": {law!r}}}}},
            "run": [{{"name": "a"}}, {{"name": "b"}}]}})
        print("running", flush=True)
        try:
            study.run(jobs=2, out={str(out)!r}, plots=False)
        except KeyboardInterrupt:
            print("KeyboardInterrupt", flush=True)
            sys.exit(3)
        sys.exit(0)
    """)
    if law == "py_law":
        script = "import vsclab\n" + PYTHON_LAW + script
    p = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True,
                         env=dict(os.environ))
    assert p.stdout.readline().strip() == "running"
    deadline = time.monotonic() + 10
    while not (out / "a.csv.part").exists() and not (out / "a.csv").exists():
        assert time.monotonic() < deadline, "the run did not start"
        time.sleep(0.05)
    time.sleep(0.2)
    t0 = time.monotonic()
    p.send_signal(signal.SIGINT)
    stdout, _ = p.communicate(timeout=20)
    assert p.returncode == 3 and "KeyboardInterrupt" in stdout
    assert time.monotonic() - t0 < 5
    left = sorted(os.listdir(out))
    assert "summary.json" not in left and "report.md" not in left
    assert not any(f.endswith((".csv", ".json", ".part")) for f in left), left


# --- the example notebook is its script -----------------------------------------------------

def test_notebook_is_made_from_its_script():
    sys.path.insert(0, os.path.join(ROOT, "examples", "python"))
    try:
        import make_notebook
    finally:
        sys.path.pop(0)
    with open(os.path.join(ROOT, "examples", "python", "pantograph.py")) as f:
        expected = make_notebook.text_of(make_notebook.notebook_of(f.read()))
    with open(os.path.join(ROOT, "examples", "python", "pantograph.ipynb")) as f:
        assert f.read() == expected, "run examples/python/make_notebook.py after editing the script"
