// vsclab.Study's C++ side: loading a study (a file or TOML text, through the study loader) and
// running it (the study runner), results as NumPy arrays.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "analyze/report_predictions.h"
#include "bindings.h"
#include "interruptible.h"
#include "session_catalog.h"
#include "study/metric_set.h"
#include "study_handle.h"
#include "table_sink.h"
#include "vsclab/studies/runner.h"
#include "vsclab/studies/study.h"

namespace py = pybind11;

namespace vsclab::python {
namespace {

std::shared_ptr<StudyHandle> load_file(const std::string& file,
                                       const std::vector<std::string>& sets) {
  py::gil_scoped_release release;
  // Loaded by the path as given (summary.json's `source`, as `vsclab run` writes it), read again
  // by `analyze`, `tune` and `run(out=...)` by its absolute path, so that a chdir since does
  // not lose it.
  PreparedStudy ps = load_study(file, *session_catalog(), sets);
  return std::make_shared<StudyHandle>(
      StudyHandle{std::move(ps), std::filesystem::absolute(file).string(), "", "", sets});
}

std::shared_ptr<StudyHandle> load_text(const std::string& text, const std::string& source_name,
                                       const std::vector<std::string>& sets) {
  py::gil_scoped_release release;
  return std::make_shared<StudyHandle>(StudyHandle{
      load_study_text(text, source_name, *session_catalog(), sets), "", text, source_name, sets});
}

/// A run's rows as a (rows × columns) array.
py::array_t<double> signal_array(const SignalTable& t) {
  const auto rows = static_cast<py::ssize_t>(t.rows());
  const auto cols = static_cast<py::ssize_t>(t.columns.size());
  py::array_t<double> a({rows, cols});
  std::copy(t.values.begin(), t.values.end(), a.mutable_data());
  return a;
}

py::dict metrics_dict(const Simulator& sim, const RunResult& r) {
  py::dict d;  // the generic metrics, then the plant's (summary.json's order)
  for (const auto& m : sim.metric_descriptions()) d[m.name.c_str()] = r.metrics.value(m.name);
  return d;
}

py::dict run_dict(const PreparedStudy& ps, std::size_t i, const RunOutcome& o,
                  const SignalTable& t) {
  const RunConfig& rc = ps.study.runs[i];
  py::dict d;
  d["name"] = rc.name;
  d["description"] = rc.description;
  d["sweep"] = rc.sweep;
  d["ok"] = o.result.ok;
  d["reason"] = o.result.reason;
  d["t_stop_s"] = o.result.t_stop_s;
  d["steps"] = o.result.steps;
  d["wall_time_s"] = o.wall_time_s;
  d["metrics"] = metrics_dict(ps.simulators[i], o.result);
  if (rc.write_signals && t.complete) {
    d["columns"] = t.columns;
    d["data"] = signal_array(t);
  } else {
    d["columns"] = py::none();
    d["data"] = py::none();
  }
  return d;
}

/// One sweep as columns: sweep_<name>.csv's, with the key values as written there (text) and
/// NaN for a metric a case does not have.
py::dict sweep_dict(const PreparedStudy& ps, const StudyOutcome& o, const SweepConfig& sc) {
  const MetricSet known(ps, sc.runs);
  std::vector<std::string> cases, bases, status, reasons, metric_names;
  std::vector<std::int64_t> draws;
  for (const auto& m : known.metrics()) metric_names.push_back(m.name);
  py::array_t<double> metrics(
      {static_cast<py::ssize_t>(sc.runs.size()), static_cast<py::ssize_t>(metric_names.size())});
  auto cell = metrics.mutable_unchecked<2>();
  for (std::size_t c = 0; c < sc.runs.size(); ++c) {
    const std::size_t i = sc.runs[c];
    const RunResult& r = o.runs[i].result;
    cases.push_back(ps.study.runs[i].name);
    bases.push_back(sc.bases[sc.case_base[c]]);
    draws.push_back(sc.case_draw[c]);
    status.push_back(r.ok ? "ok" : "failed");
    reasons.push_back(r.reason);
    for (std::size_t k = 0; k < metric_names.size(); ++k) {
      const std::optional<double> v = reported_value(r.metrics, metric_names[k]);
      cell(static_cast<py::ssize_t>(c), static_cast<py::ssize_t>(k)) = v ? *v : NAN;
    }
  }
  py::dict d;
  d["name"] = sc.name;
  d["bases"] = sc.bases;
  d["keys"] = sc.keys;
  d["case"] = cases;
  d["base"] = bases;
  d["draw"] = draws;
  d["values"] = sc.values;
  d["status"] = status;
  d["metric_names"] = metric_names;
  d["metrics"] = metrics;
  d["reason"] = reasons;
  d["select"] = sc.select;
  d["best"] = best_case(ps, o, sc);
  return d;
}

py::dict metric_units(const PreparedStudy& ps) {
  py::dict d;
  const MetricSet known(ps);
  for (const auto& m : known.metrics()) d[m.name.c_str()] = m.unit;
  return d;
}

/// Runs the study into `out` ("" : a temporary folder, removed afterwards) on `jobs` threads,
/// keeping every run's signals in memory.
py::dict run(const StudyHandle& h, const std::string& out, int jobs, bool plots, bool ensemble) {
  const PreparedStudy& ps = h.study;
  std::vector<SignalTable> tables(ps.study.runs.size());
  std::optional<TempDir> tmp;
  if (out.empty()) tmp.emplace();
  const std::filesystem::path dir = out.empty() ? tmp->path() : std::filesystem::path(out);
  std::atomic<bool> cancel{false};
  RunOptions opt;
  opt.threads = jobs;
  opt.quiet = true;
  opt.plots = plots && !out.empty();
  opt.fresh = true;  // every run simulated here, so that each has its signals in memory
  opt.ensemble = ensemble;
  opt.cancel = &cancel;
  opt.wrap_sink = [&tables](std::size_t i, SignalSink* csv) -> std::unique_ptr<SignalSink> {
    return std::make_unique<TableSink>(csv, tables[i]);
  };
  StudyOutcome o;
  run_interruptible(
      [&] {
        if (!out.empty()) {
          const TempDir copy;  // a study given as text is read from a copy of its text
          opt.report_predictions = report_predictions(ps, study_file(h, copy));
        }
        o = run_study(ps, dir, opt);
      },
      cancel);
  if (o.interrupted)  // cancelled from elsewhere: nothing complete to return
    throw std::runtime_error("vsclab: the study was interrupted");
  py::list runs;
  for (std::size_t i = 0; i < o.runs.size(); ++i)
    runs.append(run_dict(ps, i, o.runs[i], tables[i]));
  py::list sweeps;
  for (const auto& sc : ps.study.sweeps) sweeps.append(sweep_dict(ps, o, sc));
  py::dict d;
  d["study"] = ps.study.name;
  d["runs"] = runs;
  d["sweeps"] = sweeps;
  d["metric_units"] = metric_units(ps);
  d["out"] = out.empty() ? py::object(py::none()) : py::object(py::str(out));
  d["simulation_wall_time_s"] = o.simulation_wall_time_s;
  d["wall_time_s"] = o.wall_time_s;
  d["in_lanes"] = o.in_lanes;
  return d;
}

py::list run_names(const StudyHandle& h) {
  py::list l;
  for (const auto& rc : h.study.study.runs) l.append(rc.name);
  return l;
}

}  // namespace

void bind_study(py::module_& m) {
  py::class_<StudyHandle, std::shared_ptr<StudyHandle>>(m, "_Study",
                                                        "A loaded, validated study (C++ side).")
      .def_property_readonly("name", [](const StudyHandle& h) { return h.study.study.name; })
      .def_property_readonly("description",
                             [](const StudyHandle& h) { return h.study.study.description; })
      .def_property_readonly("file", [](const StudyHandle& h) { return h.file; })
      .def_property_readonly("sets", [](const StudyHandle& h) { return h.sets; })
      .def_property_readonly("run_names", &run_names)
      .def_property_readonly("sweep_names", [](const StudyHandle& h) {
        std::vector<std::string> names;
        for (const auto& sc : h.study.study.sweeps) names.push_back(sc.name);
        return names;
      });
  m.def("_load", &load_file, py::arg("file"), py::arg("sets"));
  m.def("_load_text", &load_text, py::arg("text"), py::arg("source_name"), py::arg("sets"));
  m.def("_run", &run, py::arg("study"), py::arg("out"), py::arg("jobs"), py::arg("plots"),
        py::arg("ensemble"));
}

}  // namespace vsclab::python
