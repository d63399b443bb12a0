#pragma once
/// \file study_config.h
/// A study as plain values: its runs (each closed loop's components and settings, with where
/// each key was set), sweeps, figures and report, as the loader (study.h) produces them and
/// the runner, report, figures and sweep tables read them.

#include <cstdint>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "vsclab/core/closed_loop.h"
#include "vsclab/core/params.h"
#include "vsclab/core/run_settings.h"
#include "vsclab/core/saturation.h"
#include "vsclab/core/sensor.h"
#include "vsclab/core/simulator.h"

namespace vsclab {

/// A component as configured: its registered type and the parameters the user set.
struct ComponentConfig {
  std::string type;
  ParamMap params;  ///< only the keys given by the user
  /// The real parameters given as a gain schedule (gain_schedule.h), by key: a table
  /// { schedule = "<signal>", knots = [...], values = [...] } in place of a number. Their
  /// `params` entry holds the schedule's value at the start of the run once the loop is built.
  std::map<std::string, GainSchedule> schedules;
  /// Every parameter with its effective value (defaults filled in), for the summary. A
  /// scheduled key holds the schedule in words, and each of its values is "<key>.values.<i>"
  /// (i from 1): the run key "controller.V.values.2" of a sweep or a design variable.
  ParamMap effective;
  /// Where each key was set ("file:line:col", "--set ..." or a sweep case), and the table
  /// itself, for messages.
  std::map<std::string, std::string> locations;
  std::string table_location;
};

/// A signal source as configured (a reference or a disturbance): a registered source type and
/// its parameters, or a `sum` and its terms.
struct SourceConfig {
  ComponentConfig component;
  std::vector<SourceConfig> terms;  ///< the terms of a `sum` (empty for any other type)
  /// What messages call it: "reference", "reference[2]", "disturbance.input.terms[1]", ...
  std::string part;
};

struct RunConfig {
  std::string name;
  std::string description;
  std::string paper;  ///< what the paper reports for this run (shown in the report)
  std::string sweep;  ///< the sweep that generated this run ("" for a [[run]] of the file)
  /// false for the cases of a sweep with `signals = false`: no CSV, no <run>.json, not listed
  /// under `runs` in summary.json (their results are in the sweep's table).
  bool write_signals = true;
  RunSettings settings;
  ComponentConfig plant, actuator, controller;
  std::vector<ComponentConfig> filters;
  ControllerSlotParams controller_slot;  ///< the controller slot (sample_period_s)
  /// The controller slot's sliding surface (`controller.surface`); type "" for none (the
  /// default σ = y_m,0 − r_0).
  ComponentConfig surface;
  /// The reference: one source, or one per measured channel; none when the run gives a number,
  /// the constant settings.reference.
  std::vector<SourceConfig> reference;
  /// `disturbance.input` and `disturbance.output`: none, one source or one per channel.
  std::vector<SourceConfig> input_disturbance, output_disturbance;
  SaturationParams saturation;
  SensorParams sensor;
  /// The run settings, controller slot, sensor and saturation as read (with locations), for
  /// messages and the summary.
  ComponentConfig settings_config, controller_slot_config, sensor_config, saturation_config;
};

/// A straight line y = slope x + intercept drawn over a phase portrait (e.g. a sliding surface).
struct FigureLine {
  double slope = 0.0, intercept = 0.0;
  std::string title;  ///< legend entry ("" = "y = <slope> x + <intercept>" in signal names)
};

struct FigureConfig {
  /// kind: "time" | "phase" | "bode" | "sweep_map" | "sweep_box" | "sweep_grid"
  std::string name, kind, title;
  // time (and the runs of a phase portrait)
  std::vector<std::string> runs, signals, lower_signals;
  std::vector<std::string> lower_runs;  ///< runs plotted in the lower panel (default: runs)
  /// time: signals whose first-order low-passed copies (time constant lowpass_s) are plotted in
  /// the upper panel, from the rows the runs record (figures/<name>.dat)
  std::vector<std::string> lowpass;
  double lowpass_s = 0.0;
  // phase: signal y against signal x of each run, with an optional straight line
  std::optional<FigureLine> line;
  // sweep_map (a metric against a key, median and 5–95 % band per base) and sweep_box (a box
  // plot of a metric per base: 5, 25, 50, 75, 95 % percentiles)
  /// the sweep; x: the key on the x axis (sweep_map) or the signal on it (phase); y: the metric
  /// (sweep figures) or the signal on the y axis (phase)
  std::string sweep, x, y;
  double x_scale = 1.0;  ///< x values are multiplied by this (e.g. 3.6: m/s to km/h)
  std::string xlabel;
  bool logscale_y = false;
  std::string ylabel, lower_ylabel;
  std::vector<double> yrange, xrange;
  // sweep_grid (a robustness map): metric `z` over two grid keys of the sweep, `x` and `y`, one
  // cell per pair of their values for the base `base`, reduced over the cell's cases (draws and
  // the other grid keys) by `statistic`; with a `specification`, the cells where a case violates
  // it are hatched and the border of the region where every case meets it is drawn
  std::string z, base, specification, zlabel;
  std::string statistic = "max";  ///< max | min | median | mean
  double y_scale = 1.0;           ///< sweep_grid: y values are multiplied by this
  bool logscale_z = false;
  std::vector<double> zrange;  ///< sweep_grid: the colour range [min, max] (empty: the data's)
  // bode
  std::string run;
  std::vector<std::vector<std::string>> curves;  ///< blocks in series: "filter1", "actuator", ...
  std::vector<std::string> labels;
  double omega_min_rad_s = 1.0, omega_max_rad_s = 1e4;
};

/// A table (and a log-log figure) of how runs converge as their step shrinks: the chosen metric
/// and, with a `reference` run, the difference of their recorded `signal` from the reference's
/// at the times both record (max and RMS), with the observed order between consecutive runs.
struct ConvergenceConfig {
  std::vector<std::string> runs;  ///< explicit runs, then the cases of `sweep`
  std::string sweep;
  std::string metric = "max_abs_error";
  std::string title;
  std::string reference;     ///< a run computed at a much finer step ("" = none)
  std::string signal = "y";  ///< the signal compared with the reference
  std::string figure;        ///< a file name for the log-log figure ("" = none)
};

struct ReportConfig {
  std::string title;
  std::string file = "report.md";  ///< file name of the report in the output folder
  std::vector<std::string> metrics;
  std::vector<ConvergenceConfig> convergence;
};

/// A random parameter of a Monte-Carlo sweep. Each draw d gives every random key a value from
/// its distribution; keys of the same `group` share one underlying variate (e.g. the mean and the
/// harmonic of the catenary stiffness scaled together).
struct RandomParam {
  std::string key;    ///< a run key, as in `grid`
  std::string dist;   ///< uniform | uniform_rel | normal | normal_rel | integers
  std::string group;  ///< keys with the same group draw the same variate ("" = the key itself)
  double a = 0.0;     ///< uniform: low; normal: mean; integers: low; *_rel: the relative spread
  double b = 0.0;     ///< uniform: high; normal: standard deviation; integers: high
  double base_value = 0.0;  ///< *_rel: the value of the key in each base run (set per base)
  /// normal, normal_rel: the drawn value is truncated to [min, max] (a truncated normal); the
  /// infinities (the default) leave that side untruncated.
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  /// Whether min or max truncates the draw.
  bool truncated() const {
    return min > -std::numeric_limits<double>::infinity() ||
           max < std::numeric_limits<double>::infinity();
  }
};

/// A sweep: runs generated from one or several base runs (e.g. one per controller), over every
/// combination of the values of the `grid` keys and, with `draws = N`, N random draws of the
/// `random` keys. Case c = (base b, grid point g, draw d) with c = (b·G + g)·D + d; cases are
/// named <name>_000, … The random values of draw d come from a counter-based generator keyed by
/// the study seed, the sweep name, the key's group and d (with common_random_numbers, the
/// default: every base and grid point sees the same draws) or c (without): they do not depend
/// on the order runs are executed in, the thread count or the MPI rank count.
struct SweepConfig {
  std::string name;
  std::string base;                ///< the first base run
  std::string select;              ///< a metric minimised over the ok cases ("" = none)
  std::vector<std::string> bases;  ///< the base runs (at least one)
  bool allow_failures = false;     ///< failed cases do not make the study fail (exit 0)
  bool signals = true;             ///< false: cases write no CSV (only the sweep table)
  bool common_random_numbers = true;
  /// The name its random streams are keyed by: `streams`, by default the sweep's own name. Two
  /// sweeps with the same streams, seed and random keys draw the same scenarios, whatever their
  /// bases (two designs compared on the same plants).
  std::string streams;
  const std::string& stream_name() const { return streams.empty() ? name : streams; }
  /// The root of the sweep's random draws: its own `seed` key if it has one (own_seed), else
  /// [study] seed. A validation set is the training sweep's definition with another seed.
  std::uint64_t seed = 0;
  bool own_seed = false;
  std::int64_t draws = 0;         ///< random draws per base and grid point (0: no random keys)
  std::vector<std::string> keys;  ///< the grid keys, then the random keys
  std::size_t grid_keys = 0;      ///< how many of `keys` are grid keys
  std::vector<RandomParam> random;
  std::vector<std::size_t> runs;                 ///< indices into Study::runs, per case
  std::vector<std::vector<std::string>> values;  ///< per case, the value of each key (as text)
  std::vector<std::size_t> case_base;            ///< per case, the index of its base in `bases`
  std::vector<std::int64_t> case_draw;           ///< per case, its draw (0 without random keys)
  /// Metrics summarised per base in the report (empty: report.metrics).
  std::vector<std::string> stats;
};

/// One entry of a specification: metric <= bound (upper) or metric >= bound (lower).
struct SpecBound {
  std::string metric;
  double bound = 0.0;
  bool upper = true;     ///< `max = ...`: metric <= bound; `min = ...`: metric >= bound
  double scale = 1.0;    ///< the margin's unit: `scale`, else |bound|, else 1
  std::string location;  ///< where the entry is, for messages
};

/// A `[[specification]]`: a conjunction of metric bounds a design must meet on every scenario
/// (docs/certificates.md). Its robustness on a run is ρ = min over entries of the normalized
/// margin, (bound − value)/scale for `max` and (value − bound)/scale for `min`: ρ >= 0 when every
/// bound holds, negative when one is violated; a failed run or a NaN value violates (ρ = −∞).
/// Checked on N independent scenarios with k violations, it gets the certificate ε(N, k, β).
struct Specification {
  std::string name, location;
  std::vector<SpecBound> bounds;
  double beta = 1e-3;  ///< the certificates' confidence is 1 − beta
  /// A violation probability to certify (`epsilon`, NaN if not given): the reports add the
  /// number of scenarios that certify it at 1 − beta.
  double epsilon = std::numeric_limits<double>::quiet_NaN();
  std::vector<std::string> sweeps;  ///< the sweeps it is checked on (default: every sweep)
};

struct Study {
  std::string name, description;
  std::uint64_t seed = 0;  ///< [study] seed: the root of every sweep's random draws
  std::filesystem::path source;
  std::vector<RunConfig> runs;
  std::vector<FigureConfig> figures;
  std::vector<SweepConfig> sweeps;
  ReportConfig report;
  std::vector<Specification> specifications;
};

/// A validated study with one simulator per run, ready to run.
struct PreparedStudy {
  Study study;
  std::vector<Simulator> simulators;
};

}  // namespace vsclab
