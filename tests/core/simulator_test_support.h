#pragma once
/// \file simulator_test_support.h
/// Helpers of the simulator tests (test_simulator*.cpp): the mass-spring-damper loop and its
/// closed-form response, the stiff mass-spring-damper of the PI loops and their run settings.

#include <cmath>
#include <memory>
#include <string>

#include "sim_support.h"
#include "vsclab/controllers/passive.h"
#include "vsclab/core/actuators/ideal_gain.h"
#include "vsclab/core/simulator.h"
#include "vsclab/plants/mass_spring_damper.h"

namespace vsclab {

/// Closed-form response of m x'' + c x' + k x = F (underdamped) from (x0, v0).
struct MsdExact {
  double m, c, k, F, x0, v0;
  double xs() const { return F / k; }
  double sigma() const { return c / (2 * m); }
  double wn2() const { return k / m; }
  double wd() const { return std::sqrt(wn2() - sigma() * sigma()); }
  double x(double t) const {
    const double y0 = x0 - xs(), s = sigma(), w = wd();
    return xs() + std::exp(-s * t) * (y0 * std::cos(w * t) + (v0 + s * y0) / w * std::sin(w * t));
  }
  double v(double t) const {
    const double y0 = x0 - xs(), s = sigma(), w = wd();
    return std::exp(-s * t) * (v0 * std::cos(w * t) - (s * v0 + wn2() * y0) / w * std::sin(w * t));
  }
};

inline ClosedLoop msd_loop(const MassSpringDamperParams& p, std::shared_ptr<const Controller> c) {
  ClosedLoop loop;
  loop.plant = std::make_shared<MassSpringDamper>(p);
  loop.actuator = std::make_shared<IdealGain>();
  loop.controller = std::move(c);
  return loop;
}

inline std::shared_ptr<const Controller> passive(double u0) {
  return std::make_shared<Passive>(PassiveParams{.u0 = u0});
}

// A stiff, well-damped MSD under PI: m = 1, c = 20, k = 100; kp = 100, ki = 1000 gives the
// continuous characteristic polynomial s³ + 20 s² + 200 s + 1000 = (s + 10)(s² + 10 s + 100).
inline const MassSpringDamperParams kStiff{
    .mass_kg = 1.0, .damping_N_s_per_m = 20.0, .stiffness_N_per_m = 100.0};

/// The run settings of the PI loops: step 1 ms, reference r.
inline RunSettings pi_settings(double t_end, double r) {
  RunSettings s = settings(t_end, 1e-3);
  s.reference = r;
  return s;
}

}  // namespace vsclab
