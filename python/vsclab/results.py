"""What ``Study.run()`` returns: runs with their signals as NumPy arrays and their metrics, and
sweeps as tables (a NumPy structured array, or a pandas DataFrame when pandas is installed)."""

import numpy as np


class RunResult:
    """One run of a study.

    Attributes: ``name``, ``description``, ``sweep`` (the sweep that made it, "" for a run of the
    file), ``ok``, ``reason`` (why it failed, "" if ok), ``t_stop_s``, ``steps``, ``wall_time_s``,
    ``metrics`` (a dict, as in summary.json; NaN where summary.json has null), ``columns`` (the
    signal names, as in its CSV; None for a sweep case without signals) and ``data`` (the CSV's
    rows as a float64 array, rows x columns). ``result["y"]`` is one column, ``result.t`` the
    time vector.
    """

    def __init__(self, d, units):
        self.name = d["name"]
        self.description = d["description"]
        self.sweep = d["sweep"]
        self.ok = d["ok"]
        self.reason = d["reason"]
        self.t_stop_s = d["t_stop_s"]
        self.steps = d["steps"]
        self.wall_time_s = d["wall_time_s"]
        self.metrics = dict(d["metrics"])
        self.metric_units = units
        self.columns = list(d["columns"]) if d["columns"] is not None else None
        self.data = d["data"]

    @property
    def has_signals(self):
        return self.data is not None

    def _column_index(self, name):
        if self.columns is None:
            raise KeyError(f"run {self.name} recorded no signals (a sweep case with signals = false)")
        try:
            return self.columns.index(name)
        except ValueError:
            raise KeyError(f"run {self.name} has no signal {name!r}; it has: "
                           + ", ".join(self.columns)) from None

    def __getitem__(self, name):
        """The column `name` of the recorded signals (a view into ``data``)."""
        return self.data[:, self._column_index(name)]

    @property
    def t(self):
        """The time vector [s] (the column ``t``)."""
        return self["t"]

    @property
    def signals(self):
        """The signals as a dict of column name -> array."""
        return {c: self.data[:, i] for i, c in enumerate(self.columns or [])}

    def to_dataframe(self):
        """The signals as a pandas DataFrame (needs pandas)."""
        import pandas as pd
        return pd.DataFrame(self.data, columns=self.columns)

    def plot(self, *signals, ax=None, **kwargs):
        """Plots `signals` (default "y" and "reference") against t with matplotlib; returns the
        axes. ``result.plot("y", "command")`` draws them in two panels when their scales differ
        (see vsclab.plotting.plot_run)."""
        from .plotting import plot_run
        return plot_run(self, *signals, ax=ax, **kwargs)

    def __repr__(self):
        status = "ok" if self.ok else f"FAILED ({self.reason})"
        shape = "no signals" if self.data is None else f"{self.data.shape[0]} rows"
        return (f"<vsclab.RunResult {self.name}: {status}, {self.steps} steps, {shape}, "
                f"max_abs_error = {self.metrics.get('max_abs_error')}>")


def _number_or_text(values):
    """A key's values as floats when every one reads as a number, else as text."""
    try:
        return np.array([float(v) for v in values], dtype=np.float64)
    except ValueError:
        return np.array(values, dtype=str)


class SweepTable:
    """One sweep's results, the rows of sweep_<name>.csv: case, base, draw, each key's value,
    status, each metric, reason.

    ``table.array`` is a NumPy structured array with those fields (key values as float where they
    are numbers, metrics as float64 with NaN where the case has none), ``table.to_dataframe()``
    the same as a pandas DataFrame. ``table.best`` is the case its ``select`` metric chose.
    """

    def __init__(self, d):
        self.name = d["name"]
        self.bases = list(d["bases"])
        self.keys = list(d["keys"])
        self.metric_names = list(d["metric_names"])
        self.select = d["select"]
        self.best = d["best"]
        values = d["values"]
        columns = [("case", np.array(d["case"], dtype=str)),
                   ("base", np.array(d["base"], dtype=str)),
                   ("draw", np.array(d["draw"], dtype=np.int64))]
        for k, key in enumerate(self.keys):
            columns.append((key, _number_or_text([v[k] for v in values])))
        columns.append(("status", np.array(d["status"], dtype=str)))
        metrics = np.asarray(d["metrics"])
        for k, m in enumerate(self.metric_names):
            columns.append((m, metrics[:, k]))
        columns.append(("reason", np.array(d["reason"], dtype=str)))
        n = len(d["case"])
        dtype = [(name, col.dtype if len(col) else np.float64) for name, col in columns]
        self.array = np.empty(n, dtype=dtype)
        for name, col in columns:
            self.array[name] = col

    def __len__(self):
        return len(self.array)

    def __getitem__(self, field):
        return self.array[field]

    def to_dataframe(self):
        """The table as a pandas DataFrame (needs pandas)."""
        import pandas as pd
        return pd.DataFrame.from_records(self.array)

    @property
    def table(self):
        """A pandas DataFrame when pandas is importable, else the structured array."""
        try:
            return self.to_dataframe()
        except ImportError:
            return self.array

    def plot_map(self, key, metric, ax=None, **kwargs):
        """The sweep's map figure: `metric` against `key`, median and 5-95 % band per base."""
        from .plotting import plot_sweep_map
        return plot_sweep_map(self, key, metric, ax=ax, **kwargs)

    def plot_box(self, metric, ax=None, **kwargs):
        """The sweep's box figure: 5, 25, 50, 75, 95 % of `metric` per base."""
        from .plotting import plot_sweep_box
        return plot_sweep_box(self, metric, ax=ax, **kwargs)

    def __repr__(self):
        return f"<vsclab.SweepTable {self.name}: {len(self)} cases, bases {self.bases}>"


class Results:
    """A study's results: ``results.runs`` (a dict name -> RunResult, in study order, sweep
    cases included), ``results["test2"]``, ``results.sweeps`` (name -> SweepTable),
    ``results.metrics`` (name -> metrics dict), ``results.out`` (the output folder, or None),
    ``results.in_lanes`` (how many runs were stepped in SIMD ensembles, the lane path)."""

    def __init__(self, d):
        self.study = d["study"]
        self.metric_units = dict(d["metric_units"])
        self.runs = {r["name"]: RunResult(r, self.metric_units) for r in d["runs"]}
        self.sweeps = {s["name"]: SweepTable(s) for s in d["sweeps"]}
        self.out = d["out"]
        self.simulation_wall_time_s = d["simulation_wall_time_s"]
        self.wall_time_s = d["wall_time_s"]
        self.in_lanes = d["in_lanes"]

    def __getitem__(self, name):
        return self.runs[name]

    def __iter__(self):
        return iter(self.runs.values())

    def __len__(self):
        return len(self.runs)

    @property
    def metrics(self):
        return {name: r.metrics for name, r in self.runs.items()}

    @property
    def ok(self):
        return all(r.ok for r in self.runs.values())

    def __repr__(self):
        return (f"<vsclab.Results {self.study}: {len(self.runs)} runs, "
                f"{len(self.sweeps)} sweeps>")
