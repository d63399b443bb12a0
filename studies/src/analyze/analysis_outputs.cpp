#include "analyze/analysis_outputs.h"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "analyze/nearest_orbit.h"
#include "outputs/report_text.h"
#include "vsclab/core/csv_writer.h"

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
           {"saturation_margin", num(lp.saturation_margin)},
           {"operating_time_s", lp.point.t_s}}}};
  Json hb = Json::array(), lprs = Json::array(), sampled = Json::array();
  for (const auto& o : p.harmonic_balance)
    hb.push_back({{"omega_rad_s", o.omega_rad_s},
                  {"frequency_hz", o.frequency_hz},
                  {"amplitude", amplitudes(o.sigma_amplitude, o.command_amplitude,
                                           o.plant_input_amplitude, o.output_amplitudes)},
                  {"loeb", num(o.loeb)},
                  {"stable", o.stable},
                  {"filtering_ratio", num(o.filtering.ratio)},
                  {"filtering_passes", o.filtering.passes},
                  {"reaches_saturation", reaches_saturation(lp, o.plant_input_amplitude)}});
  for (const auto& o : p.lprs)
    lprs.push_back({{"omega_rad_s", o.omega_rad_s},
                    {"frequency_hz", o.frequency_hz},
                    {"amplitude", amplitudes(o.sigma_amplitude, o.command_amplitude,
                                             o.plant_input_amplitude, o.output_amplitudes)},
                    {"reaches_saturation", reaches_saturation(lp, o.plant_input_amplitude)}});
  for (const auto& o : p.sampled)
    sampled.push_back({{"half_period_samples", o.half_period_samples},
                       {"omega_rad_s", o.omega_rad_s},
                       {"frequency_hz", o.frequency_hz},
                       {"amplitude", amplitudes(o.sigma_amplitude, o.command_amplitude,
                                                o.plant_input_amplitude, o.output_amplitudes)},
                       {"sigma_sample_amplitude", num(o.sigma_sample_amplitude)},
                       {"spectral_radius", num(o.spectral_radius)},
                       {"reaches_saturation", reaches_saturation(lp, o.plant_input_amplitude)}});
  j["harmonic_balance"] = hb;
  j["lprs"] = lprs;
  j["sampled_orbits"] = sampled;
  return j;
}

Json simulated_json(const SimulatedChattering& s) {
  return Json{{"ok", s.ok},
              {"reason", s.reason},
              {"t_from_s", s.t_from_s},
              {"chatter_frequency_hz", num(s.chatter_frequency_hz)},
              {"sigma_frequency_hz", s.sigma.crossings >= 2 ? num(s.sigma.frequency_hz) : Json()},
              {"sigma_amplitude", num(s.sigma.amplitude)},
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

/// One predicted orbit, flattened for the CSV and the table.
struct Row {
  std::string method;  ///< harmonic_balance | lprs | sampled_orbit
  int index = 0;
  double frequency_hz = 0, sigma_amplitude = 0, command_amplitude = 0;
  std::string check;  ///< the filtering check and stability; N and ρ for a sampled orbit
  bool stable = true, filtering_passes = true;
  double filtering_ratio = NAN;
  int half_period = 0;
  bool saturates = false;  ///< its plant input reaches the saturation (linear_part.h)
};

std::vector<Row> rows_of(const analysis::Predictions& p) {
  std::vector<Row> rows;
  int i = 0;
  for (const auto& o : p.harmonic_balance)
    rows.push_back(
        {"harmonic_balance", i++, o.frequency_hz, o.sigma_amplitude, o.command_amplitude,
         fmt::format("filtering {:.3f} {}, {}", o.filtering.ratio,
                     o.filtering.passes ? "passes" : "fails", o.stable ? "stable" : "unstable"),
         o.stable, o.filtering.passes, o.filtering.ratio, 0,
         reaches_saturation(p.linear, o.plant_input_amplitude)});
  i = 0;
  for (const auto& o : p.lprs)
    rows.push_back({"lprs", i++, o.frequency_hz, o.sigma_amplitude, o.command_amplitude,
                    "exact for the relay (hold as a delay T/2)", true, true, NAN, 0,
                    reaches_saturation(p.linear, o.plant_input_amplitude)});
  i = 0;
  for (const auto& o : p.sampled)
    rows.push_back({"sampled_orbit", i++, o.frequency_hz, o.sigma_amplitude, o.command_amplitude,
                    fmt::format("N = {}, rho = {:.4f}", o.half_period_samples, o.spectral_radius),
                    o.spectral_radius < 1.0, true, NAN, o.half_period_samples,
                    reaches_saturation(p.linear, o.plant_input_amplitude)});
  for (Row& w : rows)
    if (w.saturates) w.check += "; reaches the saturation: not this orbit";
  return rows;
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
    for (const Row& w : rows_of(*r.predictions))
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

/// The sampled orbit nearest the simulated σ's frequency (the one a run reaches depends on its
/// initial state: docs/chattering.md, section 7).
const Row* nearest_sampled(const std::vector<Row>& rows, double f_sim) {
  const std::size_t i = nearest_orbit(
      rows, f_sim, [](const Row& w) { return w.frequency_hz; },
      [](const Row& w) { return w.method == "sampled_orbit"; });
  return i < rows.size() ? &rows[i] : nullptr;
}

void table_rows(std::string& md, const RunAnalysis& r) {
  const SimulatedChattering& s = r.simulated;
  const double f_sim = s.chatter_frequency_hz;
  const double f_sigma = s.sigma.crossings >= 2 ? s.sigma.frequency_hz : NAN;
  const std::vector<Row> rows = rows_of(*r.predictions);
  std::size_t sampled = 0;
  for (const Row& w : rows) sampled += w.method == "sampled_orbit" ? 1 : 0;
  const Row* near = nearest_sampled(rows, std::isfinite(f_sigma) ? f_sigma : f_sim);
  auto line = [&](const Row& w, const std::string& method) {
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", r.name,
                      r.controller, method, report_number(w.frequency_hz), report_number(f_sim),
                      percent(w.frequency_hz, f_sim), report_number(f_sigma),
                      percent(w.frequency_hz, f_sigma), report_number(w.sigma_amplitude),
                      report_number(s.sigma.amplitude),
                      percent(w.sigma_amplitude, s.sigma.amplitude), escape_pipes(w.check));
  };
  for (const Row& w : rows) {
    if (w.method == "harmonic_balance") line(w, "harmonic balance");
    if (w.method == "lprs") line(w, "LPRS");
  }
  if (near)
    line(*near, sampled == 1 ? "sampled orbit"
                             : fmt::format("sampled orbit nearest σ's (of {})", sampled));
  if (rows.empty())
    md += fmt::format("| {} | {} | none in the band | | {} | | {} | | | {} | | |\n", r.name,
                      r.controller, report_number(f_sim), report_number(f_sigma),
                      report_number(s.sigma.amplitude));
  if (!s.ok)
    md += fmt::format("| {} | | the simulation failed: {} | | | | | | | | | |\n", r.name,
                      escape_pipes(s.reason));
}

}  // namespace

std::string analysis_table(const std::vector<RunAnalysis>& runs) {
  std::string md =
      "| run | law | prediction | f [Hz] | chatter_frequency_hz | err | σ crossings [Hz] | err "
      "| a(σ) | a(σ) simulated | err | check |\n"
      "|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---|\n";
  std::string skipped;
  for (const auto& r : runs) {
    if (r.predictions)
      table_rows(md, r);
    else
      skipped += fmt::format("- `{}` ({}): {}\n", r.name, r.controller, r.skipped);
  }
  if (!skipped.empty()) md += "\nNot analysed:\n\n" + skipped;
  return md;
}

void write_analysis_outputs(const fs::path& out, const std::string& study_name,
                            const std::vector<RunAnalysis>& runs) {
  fs::create_directories(out);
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
        "run. f: the predicted frequency; chatter_frequency_hz: the run's summary metric (the "
        "error's spectral line, — when there is none); σ crossings: the frequency of σ's "
        "crossings of its mean in the metrics window; a(σ): the amplitude of σ (predicted; "
        "simulated: half its peak-to-peak in the window). The harmonic balance is to be "
        "believed where its filtering check passes (|W(3jω)|/|W(jω)| ≤ 0.1); the LPRS is exact "
        "for the relay with the hold as a delay; a sampled orbit is exact with the hold, and "
        "the one shown is the one nearest the simulated σ's frequency. All three assume a "
        "symmetric orbit about the operating point: \"reaches the saturation\" marks an orbit "
        "whose plant input would swing past the saturation, which clips it on one side.\n\n"
     << analysis_table(runs);
  if (!md) throw std::runtime_error("cannot write " + (out / "analysis.md").string());
}

}  // namespace vsclab
