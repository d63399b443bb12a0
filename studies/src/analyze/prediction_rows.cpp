#include "analyze/prediction_rows.h"

#include <fmt/format.h>

#include <cmath>

#include "analyze/nearest_orbit.h"

namespace vsclab {
namespace {

/// Loeb's verdict on the LPRS orbit: that of the harmonic-balance solution nearest it in
/// frequency, if within PredictionRow::kSameOrbitRatio; nullptr otherwise.
const analysis::Oscillation* same_orbit(const analysis::Predictions& p, double f_hz) {
  const std::size_t i = nearest_orbit(
      p.harmonic_balance, f_hz, [](const analysis::Oscillation& o) { return o.frequency_hz; });
  if (i >= p.harmonic_balance.size()) return nullptr;
  const double ratio = p.harmonic_balance[i].frequency_hz / f_hz;
  return ratio <= PredictionRow::kSameOrbitRatio && 1.0 / ratio <= PredictionRow::kSameOrbitRatio
             ? &p.harmonic_balance[i]
             : nullptr;
}

/// The long run of the relay loop with the delay from the orbit perturbed (relay_long_run.h).
std::string long_run_text(const analysis::RelayLongRun& r, bool stable) {
  std::string s = fmt::format(
      "long run ({:.3g} s, the loop with the delay, from the orbit "
      "perturbed by {:.0e}): ",
      r.duration_s, r.initial_deviation);
  if (r.stays)
    s += fmt::format("stays (deviation {:.2g})", r.final_deviation);
  else if (std::isfinite(r.left_after_s))
    s += fmt::format("leaves after {:.3g} s (deviation {:.2g})", r.left_after_s,
                     r.largest_deviation);
  else
    s += fmt::format("leaves (deviation {:.2g})", r.final_deviation);
  return s + (r.stays == stable ? ", as rho says" : ", against rho");
}

std::string lprs_stability(const analysis::Predictions& p, const analysis::RelayOscillation& o) {
  std::string s = std::isfinite(o.spectral_radius)
                      ? fmt::format("rho = {:.6f}, rate {:+.3g} 1/s: {}", o.spectral_radius,
                                    o.growth_rate_per_s, o.orbitally_stable ? "stable" : "unstable")
                      : std::string("rho undefined (the delay is not below the half-period)");
  const analysis::Oscillation* hb = same_orbit(p, o.frequency_hz);
  if (!hb) {
    s += "; Loeb: no harmonic-balance solution at this orbit";
  } else {
    s += fmt::format("; Loeb: {}", hb->stable ? "stable" : "unstable");
    if (std::isfinite(o.spectral_radius) && hb->stable != o.orbitally_stable)
      s += " (rho and Loeb disagree: rho is exact)";
  }
  return o.long_run ? s + "; " + long_run_text(*o.long_run, o.orbitally_stable) : s;
}

/// The harmonic-balance solution's Loeb verdict, and beside it for a law other than the relay
/// the monodromy of the sampled loop's orbit found by shooting from it (sampled_shooting.h).
std::string balance_stability(const analysis::Predictions& p, const analysis::Oscillation& o) {
  std::string s = fmt::format("Loeb: {}", o.stable ? "stable" : "unstable");
  if (!o.shooting) {
    if (p.shot) s += "; shooting: no periodic orbit of the sampled loop";
    return s;
  }
  const analysis::SampledShooting& h = *o.shooting;
  const double ratio = h.frequency_hz / o.frequency_hz;
  if (ratio > PredictionRow::kSameOrbitRatio || 1.0 / ratio > PredictionRow::kSameOrbitRatio)
    return s + fmt::format("; shooting: the sampled loop settles on another orbit ({:.4g} Hz)",
                           h.frequency_hz);
  s += fmt::format("; shooting: {:.4g} Hz (P = {}), rho = {:.6f}", h.frequency_hz, h.period_samples,
                   h.spectral_radius);
  if (h.neutral)
    return s + fmt::format(": neutral (a multiplier 1), the next {:.6f}", h.second_radius);
  s += fmt::format(", rate {:+.3g} 1/s: {}", h.growth_rate_per_s, h.stable ? "stable" : "unstable");
  if (h.stable != o.stable) s += " (rho and Loeb disagree: rho is exact)";
  return s;
}

PredictionRow row(const char* method, int index, double f_hz, double sigma, double command) {
  PredictionRow w;
  w.method = method, w.index = index, w.frequency_hz = f_hz;
  w.sigma_amplitude = sigma, w.command_amplitude = command;
  return w;
}

}  // namespace

std::vector<PredictionRow> prediction_rows(const analysis::Predictions& p) {
  const analysis::LinearPart& lp = p.linear;
  std::vector<PredictionRow> rows;
  int i = 0;
  for (const auto& o : p.harmonic_balance) {
    PredictionRow w =
        row("harmonic_balance", i++, o.frequency_hz, o.sigma_amplitude, o.command_amplitude);
    w.stability = balance_stability(p, o);
    w.check = fmt::format("filtering {:.3f} {}", o.filtering.ratio,
                          o.filtering.passes ? "passes" : "fails");
    w.stable = o.stable, w.filtering_passes = o.filtering.passes;
    w.filtering_ratio = o.filtering.ratio;
    w.saturates = reaches_saturation(lp, o.plant_input_amplitude);
    rows.push_back(std::move(w));
  }
  i = 0;
  for (const auto& o : p.lprs) {
    PredictionRow w = row("lprs", i++, o.frequency_hz, o.sigma_amplitude, o.command_amplitude);
    w.stability = lprs_stability(p, o);
    w.stable = o.orbitally_stable, w.spectral_radius = o.spectral_radius;
    w.saturates = reaches_saturation(lp, o.plant_input_amplitude);
    w.asymmetric = asymmetric(lp, o.command_amplitude);
    w.check = w.asymmetric ? "" : "exact for the relay (hold as a delay T/2)";
    if (w.asymmetric && o.asymmetric) {  // the exact asymmetric orbit replaces the symmetric one
      const analysis::AsymmetricRelayOscillation& a = *o.asymmetric;
      w.method = "lprs_asymmetric";
      w.frequency_hz = a.frequency_hz, w.sigma_amplitude = a.sigma_amplitude;
      w.stability = fmt::format(
          "rho = {:.6f}, rate {:+.3g} 1/s: {} (the period's Poincare map of the asymmetric "
          "orbit); Loeb: not for an asymmetric orbit",
          a.spectral_radius, a.growth_rate_per_s, a.orbitally_stable ? "stable" : "unstable");
      w.stable = a.orbitally_stable, w.spectral_radius = a.spectral_radius, w.asymmetric = false;
      w.check = fmt::format(
          "asymmetric orbit (command bias {:.4g}): exact for the relay (hold as a delay T/2), "
          "{:.4g} s at u0 + c, {:.4g} s at u0 - c",
          lp.command_bias, a.high_s, a.low_s);
    }
    rows.push_back(std::move(w));
  }
  i = 0;
  for (const auto& o : p.sampled) {
    PredictionRow w =
        row("sampled_orbit", i++, o.frequency_hz, o.sigma_amplitude, o.command_amplitude);
    // ρ(Φ) = 1 (W has a pole on the imaginary axis, such as the integrator of a law that
    // commands a rate): neutral, not stable (radius_verdict.h).
    w.stability =
        fmt::format("N = {}, rho(Phi) = {:.4f}{}", o.half_period_samples, o.spectral_radius,
                    o.neutral ? " (neutral: W has a pole on the imaginary axis)" : "");
    w.stable = o.stable;
    w.spectral_radius = o.spectral_radius;
    w.half_period = o.half_period_samples;
    w.saturates = reaches_saturation(lp, o.plant_input_amplitude);
    rows.push_back(std::move(w));
  }
  const double level = p.describing_function.relay_level;
  for (PredictionRow& w : rows) {
    w.asymmetric =
        w.method != "lprs_asymmetric" && (w.asymmetric || (level > 0.0 && asymmetric(lp, level)));
    auto add = [&](const std::string& s) { w.check += (w.check.empty() ? "" : "; ") + s; };
    if (w.saturates) add("reaches the saturation: not this orbit");
    if (w.asymmetric)
      add(
          fmt::format("asymmetric (command bias {:.4g} against the relay level {:.4g}): the "
                      "symmetric prediction does not apply",
                      lp.command_bias, level > 0.0 ? level : w.command_amplitude));
  }
  return rows;
}

}  // namespace vsclab
