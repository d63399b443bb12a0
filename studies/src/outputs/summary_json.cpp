#include "outputs/summary_json.h"

#include <cmath>

#include "study/metric_set.h"
#include "vsclab/core/sources/sum_source.h"
#include "vsclab/core/version.h"

namespace vsclab {
namespace {

/// Non-finite numbers as the strings "inf", "-inf", "nan" (JSON has no literal for them).
Json number_or_text(double d) {
  return std::isfinite(d) ? Json(d) : Json(d > 0 ? "inf" : d < 0 ? "-inf" : "nan");
}

Json to_json(const ParamValue& v) {
  struct V {
    Json operator()(double d) const { return number_or_text(d); }
    Json operator()(std::int64_t i) const { return Json(i); }
    Json operator()(bool b) const { return Json(b); }
    Json operator()(const std::string& s) const { return Json(s); }
    Json operator()(const std::vector<double>& xs) const {
      Json a = Json::array();
      for (double x : xs) a.push_back(number_or_text(x));
      return a;
    }
  };
  return std::visit(V{}, v);
}

Json params_json(const ParamMap& m) {
  Json o = Json::object();
  for (const auto& [k, v] : m) o[k] = to_json(v);
  return o;
}

Json component_json(const ComponentConfig& c) {
  return Json{{"type", c.type}, {"params", params_json(c.effective)}};
}

/// A source: {type, params}, and a sum's terms.
Json source_json(const SourceConfig& s) {
  Json j = component_json(s.component);
  if (s.component.type == SumSource::kName) {
    Json terms = Json::array();
    for (const auto& t : s.terms) terms.push_back(source_json(t));
    j["terms"] = std::move(terms);
  }
  return j;
}

/// One source as an object, one per channel as a list.
Json sources_json(const std::vector<SourceConfig>& list) {
  if (list.size() == 1) return source_json(list[0]);
  Json a = Json::array();
  for (const auto& s : list) a.push_back(source_json(s));
  return a;
}

/// The components of the loop; surface, reference and disturbance only when the run has them.
Json components_json(const RunConfig& rc) {
  Json filters = Json::array();
  for (const auto& f : rc.filters) filters.push_back(component_json(f));
  const double period_s = rc.controller_slot.sample_period_s > 0
                              ? rc.controller_slot.sample_period_s
                              : rc.settings.step_s;
  Json j = {{"plant", component_json(rc.plant)},
            {"filters", filters},
            {"actuator", component_json(rc.actuator)},
            {"controller", component_json(rc.controller)},
            {"controller_sample_period_s", period_s},
            {"saturation", params_json(rc.saturation_config.effective)},
            {"sensor", params_json(rc.sensor_config.effective)}};
  if (!rc.surface.type.empty()) j["surface"] = component_json(rc.surface);
  if (!rc.reference.empty()) j["reference"] = sources_json(rc.reference);
  Json disturbance = Json::object();
  if (!rc.input_disturbance.empty()) disturbance["input"] = sources_json(rc.input_disturbance);
  if (!rc.output_disturbance.empty()) disturbance["output"] = sources_json(rc.output_disturbance);
  if (!disturbance.empty()) j["disturbance"] = std::move(disturbance);
  return j;
}

Json number_or_null(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

/// The plant's auxiliary signals at an instant, by name.
Json aux_json(const std::vector<std::string>& names, const std::vector<double>& values) {
  Json o = Json::object();
  for (std::size_t k = 0; k < values.size() && k < names.size(); ++k) o[names[k]] = values[k];
  return o;
}

Json exceedances_json(const Metrics& m) {
  Json ex = Json::array();
  for (const auto& e : m.exceedances)
    ex.push_back({{"t_start_s", e.t_start_s},
                  {"t_end_s", e.t_end_s},
                  {"t_peak_s", e.t_peak_s},
                  {"peak_abs_error", e.peak_abs_error},
                  {"at_peak", aux_json(m.aux_names, e.aux_at_peak)}});
  return ex;
}

Json error_profile_json(const Metrics& m) {
  Json profile = Json::array();
  for (const auto& p : m.profile)
    profile.push_back({{"t_start_s", p.t_start_s},
                       {"t_end_s", p.t_end_s},
                       {"t_peak_s", p.t_peak_s},
                       {"max_abs_error", p.max_abs_error},
                       {"rms_error", p.rms_error},
                       {"at_peak", aux_json(m.aux_names, p.aux_at_peak)}});
  return profile;
}

}  // namespace

Json config_json(const RunConfig& rc, const Simulator& sim) {
  return {{"settings", params_json(rc.settings_config.effective)},
          {"reach_band_used", sim.reach_band()},
          {"components", components_json(rc)}};
}

Json run_entry(const RunConfig& rc, const Simulator& sim, const RunResult& r) {
  Json metrics = Json::object();  // the generic metrics, then the plant's
  for (const auto& m : sim.metric_descriptions())
    metrics[m.name] = number_or_null(r.metrics.value(m.name));
  Json cfg = config_json(rc, sim);
  return {{"name", rc.name},
          {"status", r.ok ? "ok" : "failed"},
          {"reason", r.ok ? Json(nullptr) : Json(r.reason)},
          {"description", rc.description},
          {"paper", rc.paper},
          {"t_stop_s", r.t_stop_s},
          {"steps", r.steps},
          {"metrics", metrics},
          {"at_max_abs_error", aux_json(r.metrics.aux_names, r.metrics.aux_at_max)},
          {"exceedances", exceedances_json(r.metrics)},
          {"error_profile", error_profile_json(r.metrics)},
          {"settings", cfg["settings"]},
          {"reach_band_used", cfg["reach_band_used"]},
          {"components", cfg["components"]},
          {"files", {{"signals", rc.name + ".csv"}, {"summary", rc.name + ".json"}}}};
}

Json sweep_entry(const Study& st, const SweepConfig& sc, const std::string& best,
                 const std::vector<std::string>& tables) {
  Json cases = Json::array();
  if (sc.signals)
    for (std::size_t c = 0; c < sc.runs.size(); ++c) {
      Json values = Json::object();
      for (std::size_t k = 0; k < sc.keys.size(); ++k) values[sc.keys[k]] = sc.values[c][k];
      cases.push_back({{"run", st.runs[sc.runs[c]].name}, {"values", values}});
    }
  return {{"name", sc.name},
          {"base", sc.base},
          {"bases", sc.bases},
          {"keys", sc.keys},
          {"draws", sc.draws},
          {"select", sc.select},
          {"allow_failures", sc.allow_failures},
          {"signals", sc.signals},
          {"best", best.empty() ? Json(nullptr) : Json(best)},
          {"tables", tables},
          {"cases", cases}};
}

Json study_summary(const PreparedStudy& ps, Json runs, Json sweeps,
                   const std::vector<std::string>& figure_files) {
  const Study& st = ps.study;
  Json units = Json::object(), better = Json::object();
  const MetricSet known(ps);
  for (const auto& m : known.metrics()) {
    units[m.name] = m.unit;
    better[m.name] = to_string(m.better);
  }
  return {{"study", st.name},
          {"description", st.description},
          {"source", st.source.generic_string()},
          {"vsclab_version", kVersion},
          {"seed", st.seed},
          {"metric_units", units},
          {"metric_better", better},
          {"runs", std::move(runs)},
          {"sweeps", std::move(sweeps)},
          {"figures", figure_files},
          {"report", st.report.file}};
}

}  // namespace vsclab
