// study.analyze() and study.tune(): `vsclab analyze`'s chattering analysis and `vsclab tune`'s
// robust design, with the tuning's progress handed to a Python callback.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <deque>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "analyze/analyze_command.h"
#include "analyze/prediction_rows.h"
#include "bindings.h"
#include "interruptible.h"
#include "session_catalog.h"
#include "study_handle.h"
#include "vsclab/studies/tuning.h"

namespace py = pybind11;

namespace vsclab::python {
namespace {

py::dict prediction_dict(const PredictionRow& p) {
  py::dict d;
  d["method"] = p.method;
  d["index"] = p.index;
  d["frequency_hz"] = p.frequency_hz;
  d["sigma_amplitude"] = p.sigma_amplitude;
  d["command_amplitude"] = p.command_amplitude;
  d["stability"] = p.stability;
  d["check"] = p.check;
  d["stable"] = p.stable;
  d["filtering_passes"] = p.filtering_passes;
  d["filtering_ratio"] = p.filtering_ratio;
  d["spectral_radius"] = p.spectral_radius;
  d["half_period"] = p.half_period;
  d["saturates"] = p.saturates;
  d["asymmetric"] = p.asymmetric;
  return d;
}

py::dict simulated_dict(const SimulatedChattering& s) {
  py::dict d;
  d["ok"] = s.ok;
  d["reason"] = s.reason;
  d["t_from_s"] = s.t_from_s;
  d["chatter_frequency_hz"] = s.chatter_frequency_hz;
  d["sigma_frequency_hz"] = s.sigma.frequency_hz;
  d["sigma_amplitude"] = s.sigma.amplitude;
  d["sigma_line_hz"] = s.sigma_line_hz;
  return d;
}

/// W(jω) of the run's linear part, a NumPy array per column (analysis::FrequencyData).
py::dict frequency_dict(const analysis::FrequencyData& f) {
  const std::pair<const char*, const std::vector<double>*> columns[] = {
      {"omega_rad_s", &f.omega_rad_s},
      {"magnitude", &f.magnitude},
      {"phase_deg", &f.phase_deg},
      {"real", &f.real},
      {"imag", &f.imag}};
  py::dict d;
  for (const auto& c : columns)
    d[c.first] = py::array_t<double>(static_cast<py::ssize_t>(c.second->size()), c.second->data());
  return d;
}

py::dict analysis_dict(const RunAnalysis& r) {
  py::dict d;
  d["name"] = r.name;
  d["controller"] = r.controller;
  d["skipped"] = r.skipped;
  py::list rows;
  if (r.predictions)
    for (const auto& p : prediction_rows(*r.predictions)) rows.append(prediction_dict(p));
  d["predictions"] = rows;
  d["simulated"] = r.predictions ? py::object(simulated_dict(r.simulated)) : py::none();
  d["frequency"] = r.predictions ? py::object(frequency_dict(r.frequency)) : py::none();
  return d;
}

/// `vsclab analyze` on the study, into `out` ("" : no files).
py::list analyze(const StudyHandle& h, const std::vector<std::string>& sets, const std::string& out,
                 int jobs, bool plots) {
  std::optional<StudyAnalysis> a;
  std::atomic<bool> cancel{false};  // the analysis has no cancel point: Ctrl-C after it ends
  run_interruptible(
      [&] {
        TempDir tmp;
        AnalyzeArgs args;
        args.study_file = study_file(h, tmp);
        args.sets = h.sets;
        args.sets.insert(args.sets.end(), sets.begin(), sets.end());
        args.threads = jobs;
        a.emplace(analyse_study(args, *session_catalog()));
        if (!out.empty()) write_study_analysis(*a, out, plots);
      },
      cancel);
  py::list runs;
  for (const auto& r : a->runs) runs.append(analysis_dict(r));
  return runs;
}

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

py::dict tune_dict(const TuneResult& t) {
  py::dict d;
  d["name"] = t.name;
  d["evaluations"] = t.evaluations;
  d["keys"] = t.keys;
  d["best"] = t.best;
  d["best_fitness"] = t.best_fitness;
  d["objective"] = t.objective;
  d["feasible"] = t.feasible;
  d["validation_objective"] = t.validation_objective;
  d["tuned_toml"] = read_text(t.tuned_file);
  return d;
}

/// Progress of the tunes, from the worker thread to the Python callback.
class ProgressQueue {
 public:
  using Event = std::tuple<std::string, std::size_t, std::size_t, double>;
  void push(Event e) {
    const std::lock_guard<std::mutex> lock(m_);
    events_.push_back(std::move(e));
  }
  std::deque<Event> take() {
    const std::lock_guard<std::mutex> lock(m_);
    return std::exchange(events_, {});
  }

 private:
  std::mutex m_;
  std::deque<Event> events_;
};

/// `vsclab tune` on the study, into `out` ("" : a temporary folder).
py::dict tune(const StudyHandle& h, const std::vector<std::string>& sets, const std::string& out,
              int jobs, bool plots, const py::object& progress) {
  std::optional<TuningOutcome> o;
  std::atomic<bool> cancel{false};
  ProgressQueue queue;
  RunOptions opt;
  opt.quiet = true;
  opt.threads = jobs;
  opt.plots = plots && !out.empty();
  opt.fresh = true;
  opt.cancel = &cancel;
  if (!progress.is_none())
    opt.on_tune_batch = [&queue](const std::string& tune, std::size_t done, std::size_t total,
                                 double best) {
      queue.push({tune, done, total, best});
    };
  py::list tunes;
  TempDir tmp;
  run_interruptible(
      [&] {
        std::vector<std::string> all = h.sets;
        all.insert(all.end(), sets.begin(), sets.end());
        const std::filesystem::path dir =
            out.empty() ? tmp.path() / "out" : std::filesystem::path(out);
        o.emplace(tune_study(study_file(h, tmp), *session_catalog(), all, dir, opt));
      },
      cancel,
      [&] {
        for (auto& [name, done, total, best] : queue.take()) progress(name, done, total, best);
      });
  if (o->interrupted) throw std::runtime_error("vsclab: the tuning was interrupted");
  for (const auto& t : o->tunes) tunes.append(tune_dict(t));
  py::dict d;
  d["tunes"] = tunes;
  d["wall_time_s"] = o->wall_time_s;
  return d;
}

}  // namespace

void bind_analysis(py::module_& m) {
  m.def("_analyze", &analyze, py::arg("study"), py::arg("sets"), py::arg("out"), py::arg("jobs"),
        py::arg("plots"));
  m.def("_tune", &tune, py::arg("study"), py::arg("sets"), py::arg("out"), py::arg("jobs"),
        py::arg("plots"), py::arg("progress"));
}

}  // namespace vsclab::python
