#include "analyze/analysis_outputs.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "analyze/nearest_orbit.h"
#include "analyze/prediction_rows.h"
#include "outputs/report_text.h"
#include "vsclab/core/csv_writer.h"
#include "vsclab/studies/output_files.h"

namespace vsclab {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

/// A finite number, or null (JSON has no NaN: "no chattering line", no crossing).
Json num(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

Json amplitudes(double sigma, double command, double plant_input, const std::vector<double>& y) {
  Json a = Json::array();
  for (const double v : y) a.push_back(num(v));
  return Json{{"sigma", num(sigma)},
              {"command", num(command)},
              {"plant_input", num(plant_input)},
              {"outputs", a}};
}

Json shooting_json(const std::optional<analysis::SampledShooting>& s) {
  if (!s) return Json();
  return Json{{"period_samples", s->period_samples},
              {"oscillations", s->oscillations},
              {"frequency_hz", s->frequency_hz},
              {"sigma_sample_amplitude", s->sigma_amplitude},
              {"spectral_radius", num(s->spectral_radius)},
              {"growth_rate_per_s", num(s->growth_rate_per_s)},
              {"second_radius", num(s->second_radius)},
              {"stable", s->stable},
              {"neutral", s->neutral}};
}

Json asymmetric_orbit_json(const std::optional<analysis::AsymmetricRelayOscillation>& a) {
  if (!a) return Json();
  return Json{{"high_s", a->high_s},
              {"low_s", a->low_s},
              {"frequency_hz", a->frequency_hz},
              {"sigma_amplitude", a->sigma_amplitude},
              {"sigma_mean", a->sigma_mean},
              {"spectral_radius", num(a->spectral_radius)},
              {"growth_rate_per_s", num(a->growth_rate_per_s)},
              {"orbitally_stable", a->orbitally_stable}};
}

Json long_run_json(const std::optional<analysis::RelayLongRun>& r) {
  if (!r) return Json();
  return Json{{"duration_s", r->duration_s},
              {"initial_deviation", r->initial_deviation},
              {"final_deviation", num(r->final_deviation)},
              {"largest_deviation", num(r->largest_deviation)},
              {"left_after_s", num(r->left_after_s)},
              {"stays", r->stays}};
}

Json harmonic_balance_json(const analysis::Predictions& p) {
  const analysis::LinearPart& lp = p.linear;
  Json hb = Json::array();
  for (const auto& o : p.harmonic_balance)
    hb.push_back({{"omega_rad_s", o.omega_rad_s},
                  {"frequency_hz", o.frequency_hz},
                  {"amplitude", amplitudes(o.sigma_amplitude, o.command_amplitude,
                                           o.plant_input_amplitude, o.output_amplitudes)},
                  {"loeb", num(o.loeb)},
                  {"stable", o.stable},
                  {"filtering_ratio", num(o.filtering.ratio)},
                  {"filtering_passes", o.filtering.passes},
                  {"reaches_saturation", reaches_saturation(lp, o.plant_input_amplitude)},
                  {"shooting", shooting_json(o.shooting)}});
  return hb;
}

Json lprs_json(const analysis::Predictions& p) {
  const analysis::LinearPart& lp = p.linear;
  Json lprs = Json::array();
  for (const auto& o : p.lprs)
    lprs.push_back({{"omega_rad_s", o.omega_rad_s},
                    {"frequency_hz", o.frequency_hz},
                    {"amplitude", amplitudes(o.sigma_amplitude, o.command_amplitude,
                                             o.plant_input_amplitude, o.output_amplitudes)},
                    {"spectral_radius", num(o.spectral_radius)},
                    {"growth_rate_per_s", num(o.growth_rate_per_s)},
                    {"orbitally_stable", o.orbitally_stable},
                    {"asymmetric", asymmetric(lp, o.command_amplitude)},
                    {"asymmetric_orbit", asymmetric_orbit_json(o.asymmetric)},
                    {"long_run", long_run_json(o.long_run)},
                    {"reaches_saturation", reaches_saturation(lp, o.plant_input_amplitude)}});
  return lprs;
}

Json sampled_orbits_json(const analysis::Predictions& p) {
  const analysis::LinearPart& lp = p.linear;
  Json sampled = Json::array();
  for (const auto& o : p.sampled)
    sampled.push_back({{"half_period_samples", o.half_period_samples},
                       {"omega_rad_s", o.omega_rad_s},
                       {"frequency_hz", o.frequency_hz},
                       {"amplitude", amplitudes(o.sigma_amplitude, o.command_amplitude,
                                                o.plant_input_amplitude, o.output_amplitudes)},
                       {"sigma_sample_amplitude", num(o.sigma_sample_amplitude)},
                       {"spectral_radius", num(o.spectral_radius)},
                       {"reaches_saturation", reaches_saturation(lp, o.plant_input_amplitude)}});
  return sampled;
}

Json predictions_json(const analysis::Predictions& p) {
  const analysis::LinearPart& lp = p.linear;
  Json j{{"describing_function", p.describing_function.name},
         {"linear_part",
          {{"relative_degree", lp.relative_degree},
           {"sample_period_s", lp.sample_period_s},
           {"delay_s", lp.delay_s},
           {"states", lp.to_sigma.A.rows()},
           {"operating_command", lp.point.command},
           {"centre_plant_input", lp.centre_plant_input},
           {"command_bias", num(lp.command_bias)},
           {"saturation_margin", num(lp.saturation_margin)},
           {"operating_time_s", lp.point.t_s}}}};
  j["harmonic_balance"] = harmonic_balance_json(p);
  j["lprs"] = lprs_json(p);
  j["sampled_orbits"] = sampled_orbits_json(p);
  Json dropped = Json::array();
  for (const auto& o : p.dropped)
    dropped.push_back({{"method", o.method},
                       {"half_period_samples", o.half_period_samples},
                       {"omega_rad_s", num(o.omega_rad_s)},
                       {"frequency_hz", num(o.frequency_hz)},
                       {"sigma_amplitude", num(o.sigma_amplitude)},
                       {"reason", o.reason}});
  j["dropped"] = dropped;
  return j;
}

Json simulated_json(const SimulatedChattering& s) {
  return Json{{"ok", s.ok},
              {"reason", s.reason},
              {"t_from_s", s.t_from_s},
              {"chatter_frequency_hz", num(s.chatter_frequency_hz)},
              {"sigma_frequency_hz", s.sigma.crossings >= 2 ? num(s.sigma.frequency_hz) : Json()},
              {"sigma_line_hz", num(s.sigma_line_hz)},
              {"sigma_amplitude", num(s.sigma.amplitude)},
              {"sigma_median_period_amplitude", num(s.sigma.median_period_amplitude)},
              {"sigma_mean", num(s.sigma.mean)},
              {"sigma_crossings", s.sigma.crossings}};
}

Json analysis_json(const std::string& study, const std::vector<RunAnalysis>& runs) {
  Json list = Json::array();
  for (const auto& r : runs) {
    Json j{{"name", r.name}, {"controller", r.controller}};
    if (!r.predictions) {
      j["skipped"] = r.skipped;
    } else {
      j.update(predictions_json(*r.predictions));
      j["simulated"] = simulated_json(r.simulated);
    }
    list.push_back(std::move(j));
  }
  return Json{{"study", study}, {"runs", list}};
}

void write_csv(const fs::path& file, const std::vector<RunAnalysis>& runs) {
  std::ofstream out(file);
  out << "run,controller,method,index,half_period_samples,frequency_hz,sigma_amplitude,"
         "command_amplitude,stable,filtering_ratio,filtering_passes,reaches_saturation,"
         "simulated_chatter_frequency_hz,simulated_sigma_frequency_hz,simulated_sigma_amplitude\n";
  auto g = [](double v) { return std::isfinite(v) ? fmt::format("{:.10g}", v) : std::string(); };
  for (const auto& r : runs) {
    if (!r.predictions) continue;
    const SimulatedChattering& s = r.simulated;
    for (const PredictionRow& w : prediction_rows(*r.predictions))
      out << fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", r.name, r.controller,
                         w.method, w.index, w.half_period, g(w.frequency_hz), g(w.sigma_amplitude),
                         g(w.command_amplitude), w.stable ? 1 : 0, g(w.filtering_ratio),
                         w.filtering_passes ? 1 : 0, w.saturates ? 1 : 0, g(s.chatter_frequency_hz),
                         s.sigma.crossings >= 2 ? g(s.sigma.frequency_hz) : std::string(),
                         g(s.sigma.amplitude));
  }
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

void write_frequency_data(const fs::path& file, const analysis::FrequencyData& d) {
  CsvWriter w(file);
  w.begin({"omega_rad_s", "magnitude", "magnitude_db", "phase_deg", "real", "imag"});
  for (std::size_t k = 0; k < d.omega_rad_s.size(); ++k) {
    const double v[] = {d.omega_rad_s[k], d.magnitude[k], d.magnitude_db[k],
                        d.phase_deg[k],   d.real[k],      d.imag[k]};
    w.row(v);
  }
  w.end();
}

std::string percent(double predicted, double simulated) {
  if (!std::isfinite(predicted) || !std::isfinite(simulated) || simulated == 0.0) return "—";
  return fmt::format("{:+.1f} %", 100.0 * (predicted - simulated) / simulated);
}

/// The simulated σ's frequency the predictions are compared with: its crossings of its mean
/// in the window, else its spectral line (NaN without either). Never a metric of another signal.
double sigma_frequency(const SimulatedChattering& s) {
  return s.sigma.crossings >= 2 ? s.sigma.frequency_hz : s.sigma_line_hz;
}

/// Of the rows of `method`, the one the run reaches: the nearest the simulated σ's frequency.
std::size_t reached(const std::vector<PredictionRow>& rows, const std::string& method,
                    double f_sim) {
  if (!std::isfinite(f_sim) || f_sim <= 0.0) return rows.size();
  return nearest_orbit(
      rows, f_sim, [](const PredictionRow& w) { return w.frequency_hz; },
      [&](const PredictionRow& w) { return w.method == method; });
}

/// The label of a row: its method, and whether the run reaches it (within kReachedRatio in
/// frequency of σ's), is only the nearest to what it does, or is another coexisting orbit.
std::string label(const PredictionRow& w, bool nearest, double f_sim, std::size_t of) {
  constexpr double kReachedRatio = 0.10;
  std::string m = w.method == "harmonic_balance"  ? "harmonic balance"
                  : w.method == "lprs"            ? "LPRS"
                  : w.method == "lprs_asymmetric" ? "LPRS, asymmetric"
                                                  : "sampled orbit";
  if (w.method == "sampled_orbit" && of > 1) m += fmt::format(" (of {})", of);
  if (!nearest) return m + ", not reached";
  return m + (std::fabs(w.frequency_hz - f_sim) <= kReachedRatio * f_sim ? ", reached"
                                                                         : ", nearest the run's");
}

void table_rows(std::string& md, const RunAnalysis& r) {
  const SimulatedChattering& s = r.simulated;
  const double f_sim = sigma_frequency(s);
  const std::vector<PredictionRow> rows = prediction_rows(*r.predictions);
  std::size_t sampled = 0;
  for (const PredictionRow& w : rows) sampled += w.method == "sampled_orbit" ? 1 : 0;
  const std::size_t near[] = {reached(rows, "harmonic_balance", f_sim),
                              reached(rows, "lprs", f_sim), reached(rows, "lprs_asymmetric", f_sim),
                              reached(rows, "sampled_orbit", f_sim)};
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const PredictionRow& w = rows[i];
    const bool nearest = std::find(std::begin(near), std::end(near), i) != std::end(near);
    // Of the sampled orbits (often tens coexist, with one ρ(Φ)) only the one reached is shown.
    if (w.method == "sampled_orbit" && !nearest && std::isfinite(f_sim)) continue;
    auto sim = [&](const std::string& v) { return nearest ? v : std::string(); };
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", r.name,
                      r.controller, label(w, nearest, f_sim, sampled),
                      report_number(w.frequency_hz), sim(report_number(f_sim)),
                      sim(percent(w.frequency_hz, f_sim)), sim(report_number(s.sigma_line_hz)),
                      report_number(w.sigma_amplitude), sim(report_number(s.sigma.amplitude)),
                      sim(percent(w.sigma_amplitude, s.sigma.amplitude)), escape_pipes(w.stability),
                      escape_pipes(w.check));
  }
  if (rows.empty())
    md += fmt::format("| {} | {} | none in the band | | {} | | {} | | {} | | | |\n", r.name,
                      r.controller, report_number(f_sim), report_number(s.sigma_line_hz),
                      report_number(s.sigma.amplitude));
  if (!s.ok)
    md += fmt::format("| {} | | the simulation failed: {} | | | | | | | | | |\n", r.name,
                      escape_pipes(s.reason));
}

}  // namespace

std::string analysis_table(const std::vector<RunAnalysis>& runs) {
  std::string md =
      "| run | law | prediction | f [Hz] | simulated f [Hz] (σ crossings) | err | σ line [Hz] "
      "| a(σ) | a(σ) simulated | err | stability | check |\n"
      "|---|---|---|---:|---:|---:|---:|---:|---:|---:|---|---|\n";
  std::string skipped, dropped;
  bool long_runs = false;
  for (const auto& r : runs) {
    if (r.predictions)
      for (const auto& o : r.predictions->lprs) long_runs = long_runs || o.long_run.has_value();
    if (r.predictions)
      table_rows(md, r);
    else
      skipped += fmt::format("- `{}` ({}): {}\n", r.name, r.controller, r.skipped);
    if (r.predictions)
      for (const auto& o : r.predictions->dropped)
        dropped +=
            fmt::format("- `{}` ({}): {} at {} Hz, a(σ) = {}: {}\n", r.name, r.controller, o.method,
                        report_number(o.frequency_hz), report_number(o.sigma_amplitude), o.reason);
  }
  if (!dropped.empty())
    md +=
        "\nFound but not predictions (analysis.json \"dropped\"; docs/chattering.md, section "
        "5):\n\n" +
        dropped;
  if (long_runs)
    md +=
        "\nThe long runs of the LPRS rows (docs/chattering.md, section 4, \"The long-run check\"): "
        "the deviation from each orbit against the time.\n\n![long runs](figures/long_run.png)\n";
  if (!skipped.empty()) md += "\nNot analysed:\n\n" + skipped;
  return md;
}

void write_analysis_outputs(const fs::path& out, const std::string& study_name,
                            const std::vector<RunAnalysis>& runs) {
  create_output_folder(out);
  {
    std::ofstream j(out / "analysis.json");
    j << analysis_json(study_name, runs).dump(2) << "\n";
    if (!j) throw std::runtime_error("cannot write " + (out / "analysis.json").string());
  }
  write_csv(out / "predictions.csv", runs);
  for (const auto& r : runs)
    if (r.predictions && !r.frequency.omega_rad_s.empty())
      write_frequency_data(out / (r.name + "_W.csv"), r.frequency);
  std::ofstream md(out / "analysis.md");
  md << "# Chattering analysis: " << study_name << "\n\n"
     << "Predicted (`vsclab analyze`, docs/chattering.md) against simulated chattering of each "
        "run. f: the predicted frequency; simulated f: the frequency of σ's crossings of its "
        "mean in the metrics window (the figure the errors use; σ's spectral line when it does "
        "not cross); σ line: σ's spectral line there, beside it. Predictions of σ are compared "
        "with metrics of σ only (chatter_frequency_hz, the error's spectral line, is in "
        "analysis.json). a(σ): the amplitude of σ (predicted; simulated: half its "
        "peak-to-peak in the window). Of several orbits of one method, the simulated figures "
        "stand beside the one nearest σ's frequency, the orbit the run's initial state reaches "
        "(\"reached\" within 10 %); the others are listed \"not reached\" with their stability. "
        "Stability: Loeb's criterion for the harmonic balance; for the LPRS, ρ of the exact "
        "orbit's half-period Poincaré map (stable if ρ < 1) and the slowest perturbation's "
        "growth rate per second, beside Loeb's verdict. The harmonic balance is to be "
        "believed where its filtering check passes (|W(3jω)|/|W(jω)| ≤ 0.1); the LPRS is exact "
        "for the relay with the hold as a delay; a sampled orbit is exact with the hold. All "
        "three assume a symmetric orbit about the operating point: \"reaches the saturation\" "
        "marks an orbit whose plant input would swing past the saturation, which clips it on "
        "one side, and \"asymmetric\" a relay whose command must be biased to hold σ = 0.\n\n"
     << analysis_table(runs);
  if (!md) throw std::runtime_error("cannot write " + (out / "analysis.md").string());
}

}  // namespace vsclab
