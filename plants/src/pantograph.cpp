#include "vsclab/plants/pantograph.h"

#include <fmt/format.h>

#include <Eigen/LU>
#include <cmath>
#include <numbers>

#include "pantograph_calc.h"
#include "vsclab/core/analysis/linear_part.h"
#include "vsclab/core/catalog.h"
#include "vsclab/core/coefficients.h"
#include "vsclab/core/dual.h"

namespace vsclab {

const ParamSchema<PantographParams>& PantographParams::schema() {
  using P = PantographParams;
  const Range pos = Range::positive(), nn = Range::non_negative(), any = Range::any();
  static const auto s =
      ParamSchema<P>(Pantograph::kName)
          .real("k1_N_per_m", &P::k1_N_per_m, "N/m", pos, "contact stiffness k1, eq. (4)")
          .real("b1_N_s_per_m", &P::b1_N_s_per_m, "N s/m", nn, "contact damping b1, eq. (4)")
          .real("m2_kg", &P::m2_kg, "kg", pos, "head mass m2, eq. (3)")
          .real("k2_N_per_m", &P::k2_N_per_m, "N/m", nn, "head suspension stiffness k2, eq. (3)")
          .real("b2_N_s_per_m", &P::b2_N_s_per_m, "N s/m", nn,
                "head suspension damping b2, eq. (3)")
          .real("m3_kg", &P::m3_kg, "kg", pos, "frame mass m3, eq. (3)")
          .real("k3_N_per_m", &P::k3_N_per_m, "N/m", nn, "frame stiffness k3, eq. (3)")
          .real("b3_N_s_per_m", &P::b3_N_s_per_m, "N s/m", nn, "frame damping b3, eq. (3)")
          .real("preload_N", &P::preload_N, "N", any, "pneumatic preload F on the frame")
          .real("mc0_kg", &P::mc0_kg, "kg", pos, "catenary mass, mean term m_c0 of eq. (1)")
          .real("mc1_kg", &P::mc1_kg, "kg", any, "catenary mass, first harmonic m_c1 of eq. (1)")
          .real("mc2_kg", &P::mc2_kg, "kg", any, "catenary mass, second harmonic m_c2 of eq. (1)")
          .real("bc0_N_s_per_m", &P::bc0_N_s_per_m, "N s/m", nn,
                "catenary damping, mean term b_c0 of eq. (1)")
          .real("bc1_N_s_per_m", &P::bc1_N_s_per_m, "N s/m", any,
                "catenary damping, first harmonic b_c1")
          .real("bc2_N_s_per_m", &P::bc2_N_s_per_m, "N s/m", any,
                "catenary damping, second harmonic b_c2")
          .real("kc0_N_per_m", &P::kc0_N_per_m, "N/m", pos,
                "catenary stiffness, mean term k_c0 of eq. (1)")
          .real("kc1_N_per_m", &P::kc1_N_per_m, "N/m", any,
                "catenary stiffness, first harmonic k_c1")
          .real("kc2_N_per_m", &P::kc2_N_per_m, "N/m", any,
                "catenary stiffness, second harmonic k_c2")
          .real("span_m", &P::span_m, "m", pos, "span length L, eq. (1)")
          .real("v_max_m_s", &P::v_max_m_s, "m/s", nn, "top train speed (default 350 km/h)")
          .real("t_ramp_s", &P::t_ramp_s, "s", nn,
                "time of constant acceleration from 0 to v_max; 0: v_max from t = 0")
          .real("s0_m", &P::s0_m, "m", any, "train position along the span at t = 0")
          .choice("contact", &P::contact, {"unilateral", "bilateral"},
                  "unilateral: lambda = max{...,0} (eq. 4); bilateral: the linear model (5)")
          .choice("initial_state", &P::initial_state, {"equilibrium", "rest", "custom"},
                  "static equilibrium under the preload, all zero, or z0")
          .real("initial_wire_force_N", &P::initial_wire_force_N, "N", any,
                "wire force of the initial equilibrium")
          .reals("z0", &P::z0, "m, m/s", any, 6, 6,
                 "initial state [x_c, xdot_c, x2, xdot2, x3, xdot3] if custom");
  return s;
}

namespace {
// The bodies of position_m() and catenary() (aux signals, operating-point checks, tests). The
// evaluation itself, calc_t<T> in pantograph_calc.h, computes the same position and eq. (1) on
// T with the same operations, for one case and for lanes; it does not call these.
[[gnu::always_inline]] inline double position_at(const PantographParams& p, double accel,
                                                 double t) {
  if (t <= 0.0) return p.s0_m;
  if (t < p.t_ramp_s) return p.s0_m + 0.5 * accel * t * t;
  return p.s0_m + 0.5 * p.v_max_m_s * p.t_ramp_s + p.v_max_m_s * (t - p.t_ramp_s);
}

[[gnu::always_inline]] inline CatenaryPoint catenary_at(const PantographParams& p, double wave,
                                                        double s) {
  const double c1 = std::cos(wave * s), c2 = 2.0 * c1 * c1 - 1.0;  // eq. (1); cos 2θ = 2 cos²θ − 1
  return {p.mc0_kg + p.mc1_kg * c1 + p.mc2_kg * c2,
          p.bc0_N_s_per_m + p.bc1_N_s_per_m * c1 + p.bc2_N_s_per_m * c2,
          p.kc0_N_per_m + p.kc1_N_per_m * c1 + p.kc2_N_per_m * c2};
}

/// The catenary's wave number 2π/L of eq. (1).
double wave_number(const PantographParams& p) { return 2.0 * std::numbers::pi / p.span_m; }

/// Static balance of the pantograph of `p` at position s (the catenary wave number 2π/L)
/// with constant wire force f_c (Pantograph::equilibrium).
std::vector<double> equilibrium_at(const PantographParams& p, double wave, double s, double fc) {
  // Static balance of (2)–(4) in contact: K q = [0, f_c, F] for q = [x_c, x2, x3].
  const CatenaryPoint c = catenary_at(p, wave, s);
  const double k1 = p.k1_N_per_m, k2 = p.k2_N_per_m, k3 = p.k3_N_per_m;
  Eigen::Matrix3d K;
  K << c.k_c + k1, -k1, 0.0, -k1, k1 + k2, -k2, 0.0, -k2, k2 + k3;
  const Eigen::Vector3d q = K.partialPivLu().solve(Eigen::Vector3d(0.0, fc, p.preload_N));
  return {q[0], 0.0, q[1], 0.0, q[2], 0.0};
}
}  // namespace

Pantograph::Coefficients<double> Pantograph::coefficients_of(const Params& p) {
  Params::schema().validate(p);
  // The equivalent parameters of eq. (1) must never vanish (the paper's assumption). The
  // message names the three keys with their values, whichever of them was set.
  auto check = [&](const char* key, double p0, double p1, double p2, bool strict,
                   const char* what) {
    const double worst = p0 - std::fabs(p1) - std::fabs(p2);
    if (strict ? !(worst > 0.0) : !(worst >= 0.0)) {
      std::string k1 = key, k2 = key;
      k1[2] = '1', k2[2] = '2';  // mc0_kg -> mc1_kg, mc2_kg
      throw ParamError(kName, key, fmt::format("{}", p0),
                       fmt::format("must satisfy {} - |{}| - |{}| {} 0 so that {} along the span "
                                   "(here {} - |{}| - |{}| = {})",
                                   key, k1, k2, strict ? ">" : ">=", what, p0, p1, p2, worst));
    }
  };
  check("mc0_kg", p.mc0_kg, p.mc1_kg, p.mc2_kg, true, "m_c(s) > 0");
  check("bc0_N_s_per_m", p.bc0_N_s_per_m, p.bc1_N_s_per_m, p.bc2_N_s_per_m, false, "b_c(s) >= 0");
  check("kc0_N_per_m", p.kc0_N_per_m, p.kc1_N_per_m, p.kc2_N_per_m, true, "k_c(s) > 0");
  const bool unilateral = p.contact == "unilateral";
  const double wave = wave_number(p);
  const Coefficients<double> c = by_name(
      at<kK1>(p.k1_N_per_m), at<kB1>(p.b1_N_s_per_m), at<kM2>(p.m2_kg), at<kK2>(p.k2_N_per_m),
      at<kB2>(p.b2_N_s_per_m), at<kM3>(p.m3_kg), at<kK3>(p.k3_N_per_m), at<kB3>(p.b3_N_s_per_m),
      at<kPreload>(p.preload_N), at<kMc0>(p.mc0_kg), at<kMc1>(p.mc1_kg), at<kMc2>(p.mc2_kg),
      at<kBc0>(p.bc0_N_s_per_m), at<kBc1>(p.bc1_N_s_per_m), at<kBc2>(p.bc2_N_s_per_m),
      at<kKc0>(p.kc0_N_per_m), at<kKc1>(p.kc1_N_per_m), at<kKc2>(p.kc2_N_per_m), at<kWave>(wave),
      at<kS0>(p.s0_m), at<kVmax>(p.v_max_m_s), at<kTramp>(p.t_ramp_s),
      at<kAccel>(p.t_ramp_s > 0.0 ? p.v_max_m_s / p.t_ramp_s : 0.0),
      at<kUnilateral>(unilateral ? 1.0 : 0.0));
  if (p.initial_state == "equilibrium") {
    const auto z = equilibrium_at(p, wave, p.s0_m, p.initial_wire_force_N);
    if (unilateral && !(contact_force_raw(p, z) > 0.0))
      throw ParamError(
          kName, "initial_wire_force_N", fmt::format("{}", p.initial_wire_force_N),
          fmt::format(
              "gives no static equilibrium in contact (lambda = {} N); it must be > -preload_N",
              contact_force_raw(p, z)));
  }
  return c;
}

Pantograph::Pantograph(const Params& p) : Base(kName, kStates, kInputs, kOutputs, false), p_(p) {
  set_coefficients(coefficients_of(p_));
}

double Pantograph::speed_m_s(double t) const { return speed_t(coefficients(), t); }

double Pantograph::position_m(double t) const { return position_at(p_, coefficients()[kAccel], t); }

CatenaryPoint Pantograph::catenary(double s) const {
  return catenary_at(p_, coefficients()[kWave], s);
}

// The one-case instantiation, in the unit that emits the vtable (the key function aux_names()
// is here): FusedBlock's hooks, compiled here, inline it — the simulator's per-stage call.
template void Pantograph::calc_t<double>(const Coefficients<double>&, double, const double*,
                                         const double*, double*, double*);
// On dual numbers: the exact Jacobians (FusedBlock's jacobians(), frozen_model()).
template void Pantograph::calc_t<Dual>(const Coefficients<Dual>&, double, const Dual*, const Dual*,
                                       Dual*, Dual*);

std::vector<double> Pantograph::equilibrium(double s, double fc) const {
  return equilibrium_at(p_, coefficients()[kWave], s, fc);
}

void Pantograph::initial_state_of(const Params& p, Span z0) {
  std::vector<double> z(6, 0.0);
  if (p.initial_state == "equilibrium")
    z = equilibrium_at(p, wave_number(p), p.s0_m, p.initial_wire_force_N);
  else if (p.initial_state == "custom")
    z = p.z0;
  std::copy(z.begin(), z.end(), z0.begin());
}

void Pantograph::do_metric_signals(double t, ConstSpan z, ConstSpan y, Span out) const {
  metric_signals_t<double>(coefficients(), t, z.data(), y.data(), out.data());
}

std::optional<std::string> Pantograph::do_operating_point_problem(double t, ConstSpan z,
                                                                  ConstSpan) const {
  const double lambda = contact_force_raw(z);
  if (coefficients()[kUnilateral] == 0.0 || lambda > 0.0) return std::nullopt;
  return fmt::format(
      "the contact is open at the operating point: lambda = k1 (x2 - x_c) + b1 (xdot2 - xdot_c) "
      "= {} N at s = {} m, t = {} s must be > 0 (eq. 4 has no linearisation there)",
      lambda, position_m(t), t);
}

// The frozen model (5) is the Jacobian of the evaluation (2)–(4) itself (pantograph_calc.h), on
// dual numbers (dual_jacobians, fused_block.h): the train held at s (s0 = s and t = 0, so that
// the catenary's coefficients are those at s), the contact bilateral. B's second column is the
// derivative along the preload F0, the force on m3. Eigen's matrices are column-major, the
// layout dual_jacobians writes: B's two columns are the input's and the preload's.
PantographFrozenModel Pantograph::frozen_model(double s) const {
  Coefficients<double> at_s = coefficients();
  at_s[kS0] = s;
  at_s[kUnilateral] = 0.0;
  const std::array<double, 6> z{};
  const double fc = 0.0;
  const std::size_t preload = kPreload;
  PantographFrozenModel f;
  double d = 0.0, d_preload = 0.0;
  const auto whole = [](auto& m) { return Span(m.data(), static_cast<std::size_t>(m.size())); };
  dual_jacobians<Pantograph>(at_s, 0.0, z, ConstSpan(&fc, 1), 1,
                             {whole(f.A), Span(f.B.data(), 6), whole(f.C), Span(&d, 1)},
                             std::span(&preload, 1), Span(f.B.data() + 6, 6), Span(&d_preload, 1));
  return f;
}

double Pantograph::cab1(double s) const {
  const CatenaryPoint c = catenary(s);
  const double k1 = p_.k1_N_per_m, b1 = p_.b1_N_s_per_m, m2 = p_.m2_kg, b2 = p_.b2_N_s_per_m;
  return k1 / m2 - b1 * (b1 / c.m_c + (b1 + b2) / m2) / m2;
}

int Pantograph::relative_degree(double s) const {
  const PantographFrozenModel f = frozen_model(s);
  return analysis::relative_degree({f.A, f.B.col(0), f.C, Eigen::MatrixXd::Zero(1, 1)});
}

std::vector<PlantMetric> Pantograph::metrics() const {
  using B = Better;
  using S = Statistic;
  return {
      {"mean_force", "N", "mean contact force F_m over the window", B::Neither, 0, S::Mean},
      {"std_force", "N", "standard deviation sigma of the contact force", B::Lower, 0, S::StdDev},
      {"min_force", "N", "minimum contact force", B::Higher, 0, S::Min},
      {"max_force", "N", "maximum contact force", B::Lower, 0, S::Max},
      {"stat_min_force", "N", "statistical minimum F_m - 3 sigma (EN 50367 style)", B::Higher, 0,
       S::MeanMinus3Std},
      {"stat_max_force", "N", "statistical maximum F_m + 3 sigma (EN 50367 style)", B::Lower, 0,
       S::MeanPlus3Std},
      {"contact_loss_fraction", "1", "fraction of window samples with the contact lost", B::Lower,
       1, S::Fraction},
      {"contact_loss_events", "1", "number of contact losses starting in the window", B::Lower, 1,
       S::Onsets},
  };
}

std::vector<std::string> Pantograph::aux_names() const {
  return {"speed_m_s", "speed_kmh",    "position_m", "span_position_m",
          "mc_kg",     "bc_N_s_per_m", "kc_N_per_m", "x_c_m",
          "x2_m",      "x3_m"};
}

void Pantograph::do_aux(double t, ConstSpan z, ConstSpan, Span out) const {
  const double s = position_m(t), v = speed_m_s(t);
  const CatenaryPoint c = catenary(s);
  const double in_span = s - p_.span_m * std::floor(s / p_.span_m);
  const double vals[] = {v, v * 3.6, s, in_span, c.m_c, c.b_c, c.k_c, z[0], z[2], z[4]};
  std::copy(std::begin(vals), std::end(vals), out.begin());
}

namespace builtin {
void register_pantograph(Catalog& c) {
  add_component<Pantograph>(c.plants,
                            "ATR90 pantograph on a space-varying lumped catenary, eqs. (1)-(5)");
}
}  // namespace builtin
}  // namespace vsclab
