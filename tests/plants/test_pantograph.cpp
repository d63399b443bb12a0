// Pantograph/catenary plant: eqs. (1)-(5) of Allotta et al. checked against the formulas printed
// in Section I, the static equilibrium, and the frozen model's matrix exponential.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <unsupported/Eigen/MatrixFunctions>

#include "vsclab/controllers/passive.h"
#include "vsclab/core/actuators/ideal_gain.h"
#include "vsclab/core/error.h"
#include "vsclab/core/simulator.h"
#include "vsclab/plants/pantograph.h"

namespace vsclab {
namespace {

std::vector<double> derivs(const Pantograph& p, double t, const std::vector<double>& z, double fc) {
  std::vector<double> dz(6);
  const double u[] = {fc};
  p.derivatives(t, z, u, dz);
  return dz;
}

double contact(const Pantograph& p, const std::vector<double>& z) {
  double y[1];
  const double u[] = {0.0};
  p.output(0.0, z, u, y);
  return y[0];
}

TEST(Pantograph, DefaultsAreSectionIII) {
  const Pantograph p;
  EXPECT_EQ(p.params().k1_N_per_m, 1e5);
  EXPECT_EQ(p.params().b1_N_s_per_m, 5000.0);
  EXPECT_EQ(p.params().m2_kg, 7.6);
  EXPECT_EQ(p.params().m3_kg, 9.25);
  EXPECT_EQ(p.params().preload_N, 140.0);
  EXPECT_NEAR(p.params().v_max_m_s * 3.6, 350.0, 1e-12);
}

TEST(Pantograph, CatenaryHarmonicsEq1) {
  PantographParams pp;
  pp.mc2_kg = 10.0;
  pp.kc2_N_per_m = 500.0;
  const Pantograph p(pp);
  const double L = pp.span_m;
  const CatenaryPoint c0 = p.catenary(0.0), cq = p.catenary(L / 4), ch = p.catenary(L / 2);
  EXPECT_NEAR(c0.m_c, 195 + 100 + 10, 1e-9);
  EXPECT_NEAR(cq.m_c, 195 + 0 - 10, 1e-9);  // cos(π/2) = 0, cos(π) = −1
  EXPECT_NEAR(ch.m_c, 195 - 100 + 10, 1e-9);
  EXPECT_NEAR(c0.k_c, 7000 + 3360 + 500, 1e-9);
  EXPECT_NEAR(ch.b_c, 240 - 240, 1e-9);
  EXPECT_NEAR(p.catenary(L).k_c, c0.k_c, 1e-9);  // periodic in the span
}

TEST(Pantograph, SpeedProfileAndPosition) {
  const Pantograph p;  // 0 → 97.22 m/s in 10 s
  const double vmax = 350.0 / 3.6;
  EXPECT_DOUBLE_EQ(p.speed_m_s(0.0), 0.0);
  EXPECT_NEAR(p.speed_m_s(5.0), vmax / 2, 1e-12);
  EXPECT_NEAR(p.speed_m_s(12.0), vmax, 1e-12);
  EXPECT_NEAR(p.position_m(5.0), 0.5 * (vmax / 10) * 25, 1e-9);
  EXPECT_NEAR(p.position_m(12.0), 0.5 * vmax * 10 + vmax * 2, 1e-9);
  // Position is the integral of the speed (trapezoid on a fine grid).
  double s = 0;
  for (int k = 0; k < 12000; ++k)
    s += 0.5 * (p.speed_m_s(k * 1e-3) + p.speed_m_s((k + 1) * 1e-3)) * 1e-3;
  EXPECT_NEAR(s, p.position_m(12.0), 1e-6);
}

TEST(Pantograph, StaticEquilibriumCarriesThePreload) {
  const Pantograph p;
  std::vector<double> z0(6);
  p.initial_state(z0);
  EXPECT_NEAR(contact(p, z0), 140.0, 1e-9);  // λ(0) = F with zero wire force
  for (double d : derivs(p, 0.0, z0, 0.0)) EXPECT_NEAR(d, 0.0, 1e-9);
  for (double fc : {-40.0, -100.0, 25.0}) {
    const auto z = p.equilibrium(0.0, fc);
    EXPECT_NEAR(contact(p, z), 140.0 + fc, 1e-9) << "f_c = " << fc;  // λ = F + f_c when k3 = 0
    for (double d : derivs(p, 0.0, z, fc)) EXPECT_NEAR(d, 0.0, 1e-9);
  }
  PantographParams pp;
  pp.initial_wire_force_N = -40.0;
  std::vector<double> z1(6);
  Pantograph(pp).initial_state(z1);
  EXPECT_NEAR(contact(Pantograph(pp), z1), 100.0, 1e-9);
}

TEST(Pantograph, EquilibriumWithFrameStiffnessSharesTheLoad) {
  PantographParams pp;
  pp.k3_N_per_m = 2000.0;
  const Pantograph p(pp);
  const auto z = p.equilibrium(0.0, 0.0);
  // F = λ + k3 x3: part of the preload goes to the car through k3.
  EXPECT_NEAR(contact(p, z) + pp.k3_N_per_m * z[4], pp.preload_N, 1e-9);
  EXPECT_LT(contact(p, z), pp.preload_N);
}

TEST(Pantograph, FrozenMatricesMatchTheDynamics) {
  PantographParams pp;
  pp.contact = "bilateral";
  pp.v_max_m_s = 0.0;  // train at rest: the catenary is frozen at s0
  pp.s0_m = 13.0;
  const Pantograph p(pp);
  const auto f = p.frozen_model(13.0);
  const std::vector<double> z{1e-3, -2e-2, 3e-3, 4e-2, -5e-3, 6e-2};
  const double fc = -17.0;
  Eigen::Map<const Eigen::Matrix<double, 6, 1>> zv(z.data());
  const Eigen::Matrix<double, 6, 1> expect = f.A * zv + f.B * Eigen::Vector2d(fc, pp.preload_N);
  const auto dz = derivs(p, 0.0, z, fc);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(dz[i], expect[i], 1e-9 * (1 + std::fabs(expect[i]))) << i;
  EXPECT_NEAR(contact(p, z), (f.C * zv)(0), 1e-9);
}

TEST(Pantograph, SectionIQuantities) {
  const Pantograph p;
  for (double s : {0.0, 15.0, 30.0, 47.0}) {
    const auto f = p.frozen_model(s);
    const double cb1 = (f.C * f.B.col(0))(0), cb2 = (f.C * f.B.col(1))(0);
    const double cab1 = (f.C * f.A * f.B.col(0))(0), cab2 = (f.C * f.A * f.B.col(1))(0);
    EXPECT_NEAR(cb1, 5000.0 / 7.6, 1e-9);  // C B1 = b1/m2
    EXPECT_NEAR(p.cb1(), cb1, 1e-9);
    EXPECT_NEAR(cb2, 0.0, 1e-12);  // C B2 = 0
    EXPECT_NEAR(p.cab1(s), cab1, 1e-6 * std::fabs(cab1));
    const double mc = p.catenary(s).m_c;  // the printed formula, evaluated independently
    EXPECT_NEAR(cab1, 1e5 / 7.6 - 5000.0 * (5000.0 / mc + 5020.0 / 7.6) / 7.6,
                1e-6 * std::fabs(cab1));
    EXPECT_NEAR(cab2, 5000.0 * 20.0 / (9.25 * 7.6), 1e-9);  // C A B2 = b1 b2/(m3 m2)
    EXPECT_NEAR(p.cab2(), cab2, 1e-9);
    EXPECT_EQ(p.relative_degree(s), 1);
  }
  PantographParams no_damping;
  no_damping.b1_N_s_per_m = 0.0;  // the relative degree rises when the contact damping vanishes
  EXPECT_EQ(Pantograph(no_damping).relative_degree(0.0), 2);
}

TEST(Pantograph, FreeResponseMatchesMatrixExponential) {
  PantographParams pp;
  pp.contact = "bilateral";
  pp.v_max_m_s = 0.0;
  pp.preload_N = 0.0;
  pp.initial_state = "custom";
  pp.z0 = {0.0, 0.0, 1e-3, 0.0, 0.0, 0.0};  // head displaced 1 mm, released
  auto plant = std::make_shared<Pantograph>(pp);
  ClosedLoop loop;
  loop.plant = plant;
  loop.actuator = std::make_shared<IdealGain>();
  loop.controller = std::make_shared<Passive>();
  RunSettings rs;
  rs.t_end_s = 0.05;
  rs.step_s = 1e-5;
  rs.record_states = true;
  rs.decimation = 1000;  // every 10 ms
  struct Rows : SignalSink {
    std::vector<std::vector<double>> rows;
    void begin(const std::vector<std::string>&) override {}
    void row(ConstSpan v) override { rows.emplace_back(v.begin(), v.end()); }
    void end() override {}
  } sink;
  const Simulator sim(loop, rs);
  const auto cols = sim.signal_names();
  const auto x_col = std::find(cols.begin(), cols.end(), "plant.x_c") - cols.begin();
  ASSERT_TRUE(sim.run(&sink).ok);
  const auto f = plant->frozen_model(0.0);
  Eigen::Matrix<double, 6, 1> z0;
  z0 << 0.0, 0.0, 1e-3, 0.0, 0.0, 0.0;
  ASSERT_EQ(sink.rows.size(), 6u);
  for (const auto& row : sink.rows) {
    const Eigen::Matrix<double, 6, 6> Phi = (f.A * row[0]).exp();
    const Eigen::Matrix<double, 6, 1> z = Phi * z0;
    for (int i = 0; i < 6; ++i)
      EXPECT_NEAR(row[x_col + i], z[i], 1e-9 + 1e-6 * z.cwiseAbs().maxCoeff())
          << "t = " << row[0] << ", state " << i;
  }
}

TEST(Pantograph, UnilateralContactOpens) {
  const Pantograph p;
  std::vector<double> z{0.01, 0.0, 0.0, 0.0, 0.0, 0.0};  // wire 1 cm above the head
  std::vector<double> signals(2);
  p.metric_signals(0.0, z, std::vector<double>{contact(p, z)}, signals);
  EXPECT_EQ(signals[1], 1.0);  // the contact_lost metric signal
  EXPECT_EQ(contact(p, z), 0.0);
  const auto dz = derivs(p, 0.0, z, 0.0);
  const CatenaryPoint c = p.catenary(0.0);
  EXPECT_NEAR(dz[1], -c.k_c * 0.01 / c.m_c, 1e-12);  // the wire moves freely: no λ in eq. (2)
  PantographParams bil;
  bil.contact = "bilateral";
  EXPECT_LT(contact(Pantograph(bil), z), 0.0);  // the linear model (5) pulls
}

TEST(Pantograph, ParametersAreValidated) {
  PantographParams pp;
  pp.m2_kg = -7.6;
  try {
    Pantograph p(pp);
    FAIL() << "a negative mass was accepted";
  } catch (const ParamError& e) {
    EXPECT_STREQ(e.what(), "pantograph: m2_kg = -7.6 must be > 0 (kg)");
  }
  PantographParams mc;
  mc.mc1_kg = 200.0;  // m_c(s) = 195 + 200 cos(.) vanishes
  try {
    Pantograph p(mc);
    FAIL() << "a vanishing catenary mass was accepted";
  } catch (const ParamError& e) {
    // The three keys and their values, whichever of them was set.
    EXPECT_STREQ(e.what(),
                 "pantograph: mc0_kg = 195 must satisfy mc0_kg - |mc1_kg| - |mc2_kg| > 0 so that "
                 "m_c(s) > 0 along the span (here 195 - |200| - |0| = -5)");
  }
  PantographParams fc;
  fc.initial_wire_force_N = -200.0;  // pulls harder than the preload: no equilibrium in contact
  try {
    Pantograph p(fc);
    FAIL();
  } catch (const ParamError& e) {
    EXPECT_EQ(e.key(), "initial_wire_force_N");
  }
  PantographParams z;
  z.z0 = {1, 2, 3};
  EXPECT_THROW(Pantograph{z}, ParamError);
  PantographParams c;
  c.contact = "bilaterl";
  try {
    Pantograph p(c);
    FAIL();
  } catch (const ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean \"bilateral\""), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace vsclab
