"""matplotlib figures of results (the CLI's own figures are gnuplot's and stay so).

- ``plot_run(result, "y", "command")``: signals against time, one panel per signal ("reference"
  joins the panel of "y", and "reference_<i>" that of "y_<i>" for a plant with several outputs);
- ``plot_sweep_map(table, key, metric)``: a sweep's metric against a key, the median and the
  5-95 % band per base run (the CLI's ``sweep_map`` figure);
- ``plot_sweep_box(table, metric)``: a box per base run at the 5, 25, 50, 75 and 95 %
  percentiles (the CLI's ``sweep_box`` figure).

Percentiles are numpy's default (linear interpolation), the same as the sweep tables' statistics.
Each function returns the axes it drew on; pass ``ax=`` to draw on your own.
"""

import numpy as np


def _pyplot():
    import matplotlib.pyplot as plt
    return plt


def plot_run(result, *signals, ax=None, title=None):
    """Plots signals of one run (a RunResult) against t; returns the list of axes."""
    signals = signals or ("y", "reference")

    def reference_of(s):  # y -> reference, y_1 -> reference_1
        return "reference" + s[1:] if s == "y" or s.startswith("y_") else None

    joined = {reference_of(s) for s in signals} & set(signals)
    panels = []
    for s in signals:
        if s in joined:
            continue
        panels.append([s] + ([reference_of(s)] if reference_of(s) in joined else []))
    if ax is None:
        plt = _pyplot()
        _, axes = plt.subplots(len(panels), 1, sharex=True, squeeze=False,
                               figsize=(8, 2.5 * len(panels)))
        axes = list(axes[:, 0])
    else:
        axes = list(np.atleast_1d(ax))
        if len(axes) != len(panels):
            raise ValueError(f"plot_run: {len(panels)} panels for {signals}, {len(axes)} axes given")
    t = result.t
    for a, names in zip(axes, panels):
        for name in names:
            a.plot(t, result[name], label=name,
                   linestyle="--" if name.startswith("reference") else "-")
        a.set_ylabel(names[0])
        a.grid(True, alpha=0.3)
        if len(names) > 1:
            a.legend(loc="best")
    axes[-1].set_xlabel("t [s]")
    axes[0].set_title(title or result.name)
    return axes


def _ok_finite(table, metric, base):
    a = table.array
    return (a["base"] == base) & (a["status"] == "ok") & np.isfinite(a[metric])


def plot_sweep_map(table, key, metric, ax=None, title=None):
    """Median and 5-95 % band of `metric` against `key`, per base run."""
    if ax is None:
        _, ax = _pyplot().subplots(figsize=(8, 4))
    a = table.array
    for base in table.bases:
        sel = _ok_finite(table, metric, base)
        xs = np.unique(a[key][sel])
        med, lo, hi = [], [], []
        for x in xs:
            v = a[metric][sel & (a[key] == x)]
            med.append(np.median(v))
            lo.append(np.percentile(v, 5))
            hi.append(np.percentile(v, 95))
        line, = ax.plot(xs, med, marker="o", label=base)
        ax.fill_between(xs, lo, hi, color=line.get_color(), alpha=0.2)
    ax.set_xlabel(key)
    ax.set_ylabel(metric)
    ax.set_title(title or f"{table.name}: {metric} (median, 5-95 %)")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best")
    return ax


def plot_sweep_box(table, metric, ax=None, title=None):
    """A box per base run: 25-75 % box, median line, whiskers at 5 and 95 %."""
    if ax is None:
        _, ax = _pyplot().subplots(figsize=(8, 4))
    data = [table.array[metric][_ok_finite(table, metric, b)] for b in table.bases]
    ax.boxplot(data, whis=(5, 95), showfliers=False)
    ax.set_xticks(range(1, len(table.bases) + 1))
    ax.set_xticklabels(table.bases)
    ax.set_ylabel(metric)
    ax.set_title(title or f"{table.name}: {metric} per base (5, 25, 50, 75, 95 %)")
    ax.grid(True, axis="y", alpha=0.3)
    return ax
