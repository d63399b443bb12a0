"""vsclab from Python: the study-level API of the vsclab sliding-mode control laboratory.

    import vsclab
    vsclab.list()                         # the components, by kind
    print(vsclab.describe("vsc2"))        # a component's parameters (as `vsclab describe vsc2`)
    help(vsclab.components.controllers.vsc2)  # the same schema through help()
    study = vsclab.Study.load("studies/paper.toml")
    results = study.run(jobs=2)           # NumPy signals and metrics, as `vsclab run` gives
    results["test2"].plot("y", "command")
    r = vsclab.simulate(plant="mass_spring_damper", controller={"type": "pi", "kp": 300.0},
                        reference=0.01, t_end_s=2.0, step_s=1e-4)
    vsclab.register_controller("my_law", MyLaw)  # a vsclab.Controller subclass, used by name

Bad input raises vsclab.ConfigError (a ValueError) with the loader's message: where (file:line:col
or the override), the key, the value and the rule. Ctrl-C interrupts a long run cleanly
(KeyboardInterrupt). docs/python.md is the guide.
"""

import numbers as _numbers
import os as _os
import types as _types

from . import _vsclab
from ._vsclab import ConfigError
from . import _toml
from .results import Results, RunResult, SweepTable
from .controllers import (Controller, Param, register_controller, unregister_controller,
                          registered_controllers)

ConfigError.__module__ = "vsclab"  # shown as vsclab.ConfigError in tracebacks

__all__ = ["ConfigError", "Study", "Results", "RunResult", "SweepTable", "list", "describe",
           "simulate", "components", "Controller", "Param", "register_controller",
           "unregister_controller", "registered_controllers"]

KINDS = ("plants", "actuators", "filters", "controllers", "sources", "surfaces")


def list(kind=None):  # noqa: A001 (the API's name, as `vsclab list`)
    """The registered components by kind: {kind: {name: description}}.

    `kind` (one of plants, actuators, filters, controllers, sources, surfaces) gives that kind's
    {name: description} only. The text of `vsclab list` is ``vsclab.list_text()``.
    """
    all_kinds = _vsclab._components()
    if kind is None:
        return all_kinds
    if kind not in all_kinds:
        raise ConfigError(f"list: unknown kind {kind!r}; known: {', '.join(KINDS)}")
    return all_kinds[kind]


def list_text(kind=""):
    """The text `vsclab list [KIND]` prints; ConfigError for an unknown kind, as ``list``."""
    if kind and kind not in KINDS:
        raise ConfigError(f"list_text: unknown kind {kind!r}; known: {', '.join(KINDS)}")
    return _vsclab._list_text(kind)


def describe(name):
    """The parameters of component `name` (or "run", "sensor", "saturation"): the text of
    `vsclab describe NAME` (name, type, unit, default, rule and doc of each parameter).
    ConfigError for an unknown name, with the nearest known one."""
    return _vsclab._describe_text(name)


def _component_namespace():
    """vsclab.components.<kind>.<name>: one class per component whose docstring is its schema,
    so that help() shows what `vsclab describe` shows. Also vsclab.components.run, .sensor and
    .saturation (the keys of a run, of its sensor and of its saturation)."""
    ns = _types.SimpleNamespace()
    for kind, entries in _vsclab._components().items():
        sub = _types.SimpleNamespace()
        for name in entries:
            attr = name if name.isidentifier() else name.replace("-", "_")
            setattr(sub, attr, type(attr, (), {"__doc__": describe(name),
                                               "__module__": "vsclab.components." + kind}))
        setattr(ns, kind, sub)
    for name in ("run", "sensor", "saturation"):
        setattr(ns, name, type(name, (), {"__doc__": describe(name),
                                          "__module__": "vsclab.components"}))
    return ns


components = _component_namespace()


def _sets(set):  # noqa: A002 (the CLI's --set)
    if set is None:
        return []
    if isinstance(set, str):
        return [set]
    return [str(s) for s in set]


def _jobs(jobs):
    """`jobs`: None or 0 for one thread per hardware thread, else a positive integer."""
    if jobs is None or (isinstance(jobs, _numbers.Integral) and not isinstance(jobs, bool)
                        and int(jobs) == 0):
        return max(1, _os.cpu_count() or 1)
    if isinstance(jobs, bool) or not isinstance(jobs, _numbers.Integral) or int(jobs) < 0:
        raise ConfigError(f"jobs = {jobs!r} must be None, 0 (one thread per hardware thread) or "
                          "a positive integer")
    return int(jobs)


class Study:
    """A validated study, read from a study file (``Study.load``) or a dict of the same schema
    (``Study.from_dict``). Loading validates every key, value, name, size and period, and builds
    every simulator, exactly as `vsclab run` does; bad input raises ConfigError."""

    def __init__(self, handle):
        self._h = handle

    @classmethod
    def load(cls, path, set=None):  # noqa: A002
        """Reads the study file `path`; `set` is a list of "KEY=VALUE" overrides, as
        `vsclab run --set` (KEY: defaults.<key>, all.<key> or <run>.<key>)."""
        return cls(_vsclab._load(_os.fspath(path), _sets(set)))

    @classmethod
    def from_toml(cls, text, name="<toml>", set=None):  # noqa: A002
        """The study whose file text is `text`; messages call it `name`."""
        return cls(_vsclab._load_text(text, name, _sets(set)))

    @classmethod
    def from_dict(cls, study, name="<dict>", set=None):  # noqa: A002
        """The study described by a dict of the study file's schema: {"study": {...},
        "defaults": {...}, "run": [{...}, ...], "sweep": [...], "figure": [...], "report": {...}}.
        It is written as TOML text and read by the same loader, so its errors are those of the
        file it stands for (their line:col refer to ``Study.dict_to_toml(study)``)."""
        return cls.from_toml(_toml.dumps(study, name), name, set)

    @staticmethod
    def dict_to_toml(study):
        """The study-file text that from_dict reads for `study`."""
        return _toml.dumps(study)

    @property
    def name(self):
        return self._h.name

    @property
    def description(self):
        return self._h.description

    @property
    def runs(self):
        """The names of the study's runs, sweep cases included, in study order."""
        return self._h.run_names

    @property
    def sweeps(self):
        return self._h.sweep_names

    def run(self, jobs=2, out=None, plots=True, ensemble=True):
        """Runs every run on `jobs` threads (0 or None: one per core) and returns Results.

        With `out`, the output folder gets the files of `vsclab run STUDY --out OUT` (with
        `--fresh`): each run's CSV and JSON, summary.json, report.md, the sweep tables and, with
        `plots` and gnuplot, the figures. Without it nothing is written (a temporary folder is
        used and removed). The signals of every run that records them are kept in memory as
        float64 arrays holding the CSV's values. Ctrl-C stops the run cleanly (the partial files
        removed, no summary.json written) and raises KeyboardInterrupt.
        """
        d = _vsclab._run(self._h, "" if out is None else _os.fspath(out), _jobs(jobs),
                         bool(plots), bool(ensemble))
        return Results(d)

    def analyze(self, set=None, out=None, jobs=2, plots=True):  # noqa: A002
        """The chattering analysis of `vsclab analyze`: for each run, its predicted orbits
        (harmonic balance, LPRS, exact sampled orbits: the rows of predictions.csv) beside its
        simulated chattering. Returns a dict run name -> {"controller", "skipped",
        "predictions": [dict per predicted orbit], "simulated": {...}, "frequency": W(jω)}.
        `set`: "analysis.KEY=VALUE" overrides (and study overrides). With `out`, the files of
        `vsclab analyze --out OUT`. Ctrl-C is honoured once the analysis returns."""
        runs = _vsclab._analyze(self._h, _sets(set), "" if out is None else _os.fspath(out),
                                _jobs(jobs), bool(plots))
        return {r["name"]: r for r in runs}

    def tune(self, set=None, out=None, jobs=2, plots=True, progress=None):  # noqa: A002
        """Runs every [[tune]] of the study, as `vsclab tune` (docs/tuning.md). `set`:
        overrides, e.g. "tune.<name>.budget=8" to keep a search small. `progress`: a callable
        progress(tune, done, total, best) called after each batch of designs (on the calling
        thread). Returns a list of dicts per tune: name, evaluations, keys, best (the design),
        best_fitness, objective, feasible, validation_objective, tuned_toml (the text of
        tuned.toml: ``Study.from_toml(t["tuned_toml"])`` runs it). With `out`, the files of
        `vsclab tune --out OUT --fresh`. Ctrl-C stops it cleanly (KeyboardInterrupt)."""
        if progress is not None and not callable(progress):
            raise ConfigError(f"tune: progress = {progress!r} must be None or a callable "
                              "progress(tune, done, total, best)")
        d = _vsclab._tune(self._h, _sets(set), "" if out is None else _os.fspath(out),
                          _jobs(jobs), bool(plots), progress)
        return d["tunes"]

    def __repr__(self):
        return f"<vsclab.Study {self.name}: {len(self.runs)} runs>"


def _component(value, what):
    if isinstance(value, str):
        return {"type": value}
    if isinstance(value, dict):
        return dict(value)
    raise ConfigError(f"simulate: {what} = {value!r}: give a component name or a dict "
                      "{'type': NAME, PARAM: VALUE, ...}")


def simulate(plant, controller, actuator="ideal_gain", filters=(), name="run", jobs=1, **keys):
    """One run without a study file: returns its RunResult (signals and metrics).

    `plant`, `controller` and `actuator` are a component name or a dict {"type": NAME,
    PARAM: VALUE, ...}; `filters` a list of them (one name or dict alone is a list of one). Any other keyword is a key of the run
    (`help(vsclab.components.run)`: t_end_s, step_s, stepper, reference, ...), or a table of it
    (sensor, saturation, disturbance as dicts). The run is a study {"run": [{...}]} read by
    Study.from_dict, validated as a study file is.
    """
    run = {"name": name, "plant": _component(plant, "plant"),
           "controller": _component(controller, "controller"),
           "actuator": _component(actuator, "actuator")}
    if isinstance(filters, (str, dict)):
        filters = [filters]
    if filters:
        run["filters"] = [_component(f, "filter") for f in filters]
    run.update(keys)
    study = Study.from_dict({"study": {"name": "simulate"}, "run": [run]}, name="<simulate>")
    return study.run(jobs=jobs)[name]
