#pragma once
/// \file pantograph.h
/// ATR90-type pantograph on a lumped, space-varying catenary — Allotta, Pisano, Pugi, Usai,
/// "VSC of a servo-actuated ATR90-type pantograph", Sections I and III.
///
/// Catenary equivalent parameters at the train position s along the span, eq. (1):
///   p(s) = p0 + p1 cos(2πs/L) + p2 cos(4πs/L),   p ∈ {m_c, b_c, k_c}.
///
/// Dynamics, eqs. (2)–(4), state z = [x_c, ẋ_c, x2, ẋ2, x3, ẋ3] (m, m/s) as in (5),
/// input the wire force f_c (N, ≤ 0 after the saturation: the wire can only pull),
/// output the contact force λ (N):
///   m_c ẍ_c + b_c ẋ_c + k_c x_c = λ                                            (2)
///   m2 ẍ2 = −b2 (ẋ2 − ẋ3) − k2 (x2 − x3) + f_c − λ                             (3)
///   m3 ẍ3 = −b2 (ẋ3 − ẋ2) − k2 (x3 − x2) − b3 ẋ3 − k3 x3 + F                   (3)
///   λ = max{ k1 (x2 − x_c) + b1 (ẋ2 − ẋ_c), 0 }                                 (4)
/// With contact = "bilateral" the max is dropped: the linear time-varying model (5).
///
/// Train speed: constant acceleration from 0 to v_max over t_ramp_s, then constant; the
/// position s(t) = s0 + ∫ v is evaluated in closed form (no extra state).
///
/// Initial state: the static equilibrium under the preload F with a constant wire force
/// f_c0 (default 0, so λ(0) = F + f_c0 when k3 = 0), at s0; or rest (z = 0); or a given z.

#include <Eigen/Core>
#include <vector>

#include "vsclab/core/coefficients.h"
#include "vsclab/core/fused_block.h"
#include "vsclab/core/params.h"
#include "vsclab/core/plant.h"

namespace vsclab {

struct PantographParams {
  // Pantograph, Section III.
  double k1_N_per_m = 1.0e5;     ///< contact stiffness
  double b1_N_s_per_m = 5000.0;  ///< contact damping
  double m2_kg = 7.6;            ///< head (collector) mass
  double k2_N_per_m = 3421.0;    ///< head suspension stiffness
  double b2_N_s_per_m = 20.0;    ///< head suspension damping
  double m3_kg = 9.25;           ///< frame mass
  double k3_N_per_m = 0.0;       ///< frame stiffness to the car
  double b3_N_s_per_m = 100.0;   ///< frame damping to the car
  double preload_N = 140.0;      ///< pneumatic preload F
  // Catenary, eq. (1) and Section III.
  double mc0_kg = 195.0, mc1_kg = 100.0, mc2_kg = 0.0;
  double bc0_N_s_per_m = 240.0, bc1_N_s_per_m = 240.0, bc2_N_s_per_m = 0.0;
  double kc0_N_per_m = 7000.0, kc1_N_per_m = 3360.0, kc2_N_per_m = 0.0;
  double span_m = 60.0;  ///< span length L
  // Train speed profile.
  double v_max_m_s = 350.0 / 3.6;  ///< top speed (350 km/h)
  double t_ramp_s = 10.0;          ///< time to reach v_max from rest; 0: v_max from t = 0
  double s0_m = 0.0;               ///< position in the span at t = 0 (distance from a tower)
  // Model options.
  std::string contact = "unilateral";         ///< unilateral (eq. 4) | bilateral (eq. 5)
  std::string initial_state = "equilibrium";  ///< equilibrium | rest | custom
  double initial_wire_force_N = 0.0;          ///< f_c used for the initial equilibrium
  std::vector<double> z0{0, 0, 0, 0, 0, 0};   ///< initial state for initial_state = "custom"
  static const ParamSchema<PantographParams>& schema();
};

/// Catenary equivalent parameters at one position, eq. (1).
struct CatenaryPoint {
  double m_c, b_c, k_c;
};

/// The frozen (time-invariant) matrices of (5) at a position s: ż = A z + B [f_c, F]ᵀ, λ = C z.
struct PantographFrozenModel {
  Eigen::Matrix<double, 6, 6> A;
  Eigen::Matrix<double, 6, 2> B;
  Eigen::Matrix<double, 1, 6> C;
};

/// The names of Pantograph's coefficients (coefficients.h), the class's own through its base.
struct PantographCoefficientNames {
  enum : std::size_t {
    kK1,
    kB1,
    kM2,
    kK2,
    kB2,
    kM3,
    kK3,
    kB3,
    kPreload,
    kMc0,
    kMc1,
    kMc2,
    kBc0,
    kBc1,
    kBc2,
    kKc0,
    kKc1,
    kKc2,
    kWave,
    kS0,
    kVmax,
    kTramp,
    kAccel,
    kUnilateral,
    kCoefficients
  };
};

class Pantograph final : public FusedBlock<Pantograph, Plant>,
                         public LaneCoefficients<PantographCoefficientNames> {
 public:
  using Params = PantographParams;
  static constexpr const char* kName = "pantograph";
  /// The sizes: z = [x_c, ẋ_c, x_2, ẋ_2, x_3, ẋ_3], u = f_c, y = λ (the lanes evaluate with them
  /// known to the compiler, lane_batch.h).
  static constexpr std::size_t kStates = 6, kInputs = 1, kOutputs = 1;
  explicit Pantograph(const Params& p = {});
  /// The coefficients of `p` (coefficients.h), refusing what the constructor refuses (its
  /// catenary along the span and, with initial_state = equilibrium, the contact there).
  static Coefficients<double> coefficients_of(const Params& p);
  /// Its state at the start of a run for `p` (accepted by coefficients_of), into z0 (6 entries):
  /// the static equilibrium, rest or z0, as `initial_state` says.
  static void initial_state_of(const Params& p, Span z0);
  const Params& params() const { return p_; }
  std::vector<PlantOutput> outputs() const override {
    return {{"lambda", "N", "contact force, eq. (4)"}};
  }
  /// The train speed, what a gain schedule may follow (gain_schedule.h).
  std::vector<PlantOutput> scheduling_signals() const override {
    return {{"speed", "m/s", "train speed (v_max_m_s after the ramp t_ramp_s)"}};
  }
  double scheduling_signal(std::size_t i, double t) const override {
    return i == 0 ? speed_m_s(t) : Plant::scheduling_signal(i, t);
  }
  /// Scheduling signal i (< scheduling_signals().size()) at t, for one case or W lanes (a gain
  /// schedule in lanes, LaneBlock::scheduling_signal): the speed.
  template <class T>
  static T scheduling_signal_t(const Coefficients<T>& c, std::size_t, double t) {
    return speed_t(c, t);
  }

  double speed_m_s(double t) const;
  double position_m(double t) const;
  CatenaryPoint catenary(double s_m) const;
  /// The raw contact force k1 (x2 − x_c) + b1 (ẋ2 − ẋ_c), before the max of (4).
  double contact_force_raw(ConstSpan z) const { return contact_force_raw(p_, z); }
  /// The same for the pantograph of `p`.
  static double contact_force_raw(const Params& p, ConstSpan z) {
    return p.k1_N_per_m * (z[2] - z[0]) + p.b1_N_s_per_m * (z[3] - z[1]);
  }
  /// Static equilibrium at position s with constant wire force f_c (velocities 0).
  std::vector<double> equilibrium(double s_m, double wire_force_N) const;

  /// Frozen model (5) at position s: the exact Jacobians of (2)–(4) (automatic differentiation).
  PantographFrozenModel frozen_model(double s_m) const;
  /// C B1 = b1/m2 (Section I).
  double cb1() const { return p_.b1_N_s_per_m / p_.m2_kg; }
  /// C A B1 = k1/m2 − b1 (b1/m_c + (b1 + b2)/m2)/m2 at position s (Section I).
  double cab1(double s_m) const;
  /// C A B2 = b1 b2 / (m3 m2) (Section I).
  double cab2() const { return p_.b1_N_s_per_m * p_.b2_N_s_per_m / (p_.m3_kg * p_.m2_kg); }
  /// Relative degree from the wire force f_c to λ of the frozen model at s, by the analysis's
  /// rule (analysis::relative_degree, linear_part.h): 1 when b1 ≠ 0, 2 when b1 = 0.
  int relative_degree(double s_m) const;

  std::vector<std::string> state_names() const override {
    return {"x_c", "xdot_c", "x2", "xdot2", "x3", "xdot3"};
  }
  std::vector<std::string> aux_names() const override;
  std::vector<std::string> metric_signal_names() const override {
    return {"lambda", "contact_lost"};
  }
  /// The contact-force statistics over the window (F_m, σ, F_m ± 3σ as in EN 50367, min, max)
  /// and the contact losses (fraction of samples, onsets).
  std::vector<PlantMetric> metrics() const override;
  // The lane path (fused_block.h): one evaluation for one case and for W lanes.
  /// λ of (4) into `y` and ż of (2)–(3) into `dz` (either null when not wanted), for one case
  /// (T = double) or W lanes. Defined in plants/src/pantograph_calc.h.
  template <class T>
  static void calc_t(const Coefficients<T>& c, double t, const T* z, const T* u, T* y, T* dz);
  /// The metric signals [λ, contact lost (1) or not (0)] (do_metric_signals) from the state z and
  /// the output y = λ, for one case or W lanes. Defined in plants/src/pantograph_calc.h.
  template <class T>
  static void metric_signals_t(const Coefficients<T>& c, double t, const T* z, const T* y, T* out);
  /// The train speed at t (speed_m_s), for one case or W lanes. Defined in pantograph_calc.h.
  template <class T>
  static T speed_t(const Coefficients<T>& c, double t);
  /// Lanes of one pass share the contact model (unilateral or bilateral).
  bool lanes_compatible(const Pantograph& other) const {
    return coefficients()[kUnilateral] == other.coefficients()[kUnilateral];
  }

 private:
  void do_aux(double t, ConstSpan z, ConstSpan u, Span out) const override;
  /// Unilateral contact with λ ≤ 0 at z: the max of (4) is not differentiable at λ = 0 and the
  /// open contact's linearisation (λ ≡ 0) is not the loop's (σ would not depend on f_c).
  std::optional<std::string> do_operating_point_problem(double t, ConstSpan z,
                                                        ConstSpan u) const override;
  /// [λ, contact lost (1) or not (0)]: the signals of the plant's metrics (metrics()).
  void do_metric_signals(double t, ConstSpan z, ConstSpan y, Span out) const override;

  Params p_;
};

}  // namespace vsclab
