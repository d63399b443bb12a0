// Gain schedules (gain_schedule.h): the table's interpolation and checks, and a scheduled law in
// the simulator — its parameter follows the schedule at every sample, on the time, the
// reference and the plant's train speed, and a flat schedule gives the fixed law's bits.

#include <gtest/gtest.h>

#include <cmath>

#include "../core/sim_support.h"
#include "vsclab/controllers/first_order_smc.h"
#include "vsclab/controllers/passive.h"
#include "vsclab/controllers/suboptimal_2vsc.h"
#include "vsclab/core/actuators/ideal_gain.h"
#include "vsclab/core/gain_schedule.h"
#include "vsclab/plants/double_integrator.h"
#include "vsclab/plants/pantograph.h"

namespace vsclab {
namespace {

GainSchedule table(std::string parameter, std::string signal, std::vector<double> knots,
                   std::vector<double> values) {
  return {std::move(parameter), std::move(signal), std::move(knots), std::move(values)};
}

TEST(GainSchedule, InterpolatesLinearlyAndHoldsBeyondTheEndKnots) {
  const GainSchedule s = table("V", "time", {1.0, 2.0, 4.0}, {10.0, 30.0, 20.0});
  EXPECT_EQ(s.problem(), "");
  EXPECT_EQ(s.at(0.0), 10.0);  // held below the first knot
  EXPECT_EQ(s.at(1.0), 10.0);
  EXPECT_EQ(s.at(1.5), 20.0);
  EXPECT_EQ(s.at(2.0), 30.0);  // a knot gives its value
  EXPECT_EQ(s.at(3.0), 25.0);
  EXPECT_EQ(s.at(4.0), 20.0);
  EXPECT_EQ(s.at(9.0), 20.0);  // held above the last
  EXPECT_DOUBLE_EQ(s.at(1.25), 15.0);
}

TEST(GainSchedule, ProblemNamesWhatIsWrong) {
  EXPECT_TRUE(has(table("V", "time", {1.0}, {1.0}).problem(), "at least two"));
  EXPECT_TRUE(has(table("V", "time", {1.0, 2.0}, {1.0}).problem(), "2 knots and 1 values"));
  EXPECT_TRUE(has(table("V", "time", {1.0, 3.0, 2.0}, {1.0, 1.0, 1.0}).problem(),
                  "strictly increasing: knot 3 = 2 follows knot 2 = 3"));
  EXPECT_TRUE(has(table("V", "time", {1.0, 1.0}, {1.0, 1.0}).problem(), "strictly increasing"));
  EXPECT_TRUE(has(table("V", "time", {1.0, 2.0}, {1.0, std::nan("")}).problem(), "value 2"));
}

ClosedLoop vsc2_loop(std::shared_ptr<const Plant> plant, double V, double beta) {
  ClosedLoop loop;
  loop.plant = std::move(plant);
  loop.actuator = std::make_shared<IdealGain>();
  loop.controller = std::make_shared<Suboptimal2Vsc>(Suboptimal2VscParams{V, beta});
  return loop;
}

std::shared_ptr<const Plant> double_integrator() {
  return std::make_shared<DoubleIntegrator>(DoubleIntegratorParams{1.0, {1.0, 0.0}});
}

TEST(GainSchedule, TheLawsParameterFollowsItsScheduleAtEverySample) {
  ClosedLoop loop = vsc2_loop(double_integrator(), 5.0, 0.8);
  loop.controller_schedules = {table("V", "time", {0.0, 1.0}, {2.0, 6.0})};
  RunSettings rs = settings(1.0, 1e-3);
  rs.record_aux = false;
  const MemorySink sink = run_ok(Simulator(loop, rs));
  const std::vector<double> t = sink.column("t"), u = sink.column("command");
  ASSERT_GT(t.size(), 100u);
  int nonzero = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (u[i] == 0.0) continue;  // sgn(0)
    ++nonzero;
    EXPECT_NEAR(std::fabs(u[i]), 2.0 + 4.0 * t[i], 1e-12) << "t = " << t[i];
  }
  EXPECT_GT(nonzero, 100);
}

TEST(GainSchedule, AFlatScheduleGivesTheFixedLawsBits) {
  const ClosedLoop fixed = vsc2_loop(double_integrator(), 5.0, 0.8);
  ClosedLoop flat = vsc2_loop(double_integrator(), 5.0, 0.8);
  flat.controller_schedules = {table("V", "time", {0.0, 1.0}, {5.0, 5.0}),
                               table("beta", "reference", {-1.0, 1.0}, {0.8, 0.8})};
  const RunSettings rs = settings(1.0, 1e-3);
  EXPECT_EQ(run_ok(Simulator(fixed, rs)).rows, run_ok(Simulator(flat, rs)).rows);
}

TEST(GainSchedule, FollowsTheReferenceAndThePlantsTrainSpeed) {
  {  // the reference: a constant 0.5 on the schedule's knots [0, 1] -> V = 3
    ClosedLoop loop = vsc2_loop(double_integrator(), 5.0, 0.8);
    loop.controller_schedules = {table("V", "reference", {0.0, 1.0}, {2.0, 4.0})};
    RunSettings rs = settings(0.5, 1e-3);
    rs.reference = 0.5;
    std::size_t checked = 0;
    for (double u : run_ok(Simulator(loop, rs)).column("command"))
      if (u != 0.0) {
        EXPECT_EQ(std::fabs(u), 3.0);
        ++checked;
      }
    EXPECT_GT(checked, 100u);
  }
  {  // the pantograph's speed, ramping from 0 to 50 m/s over 1 s: V from 100 to 200 N/s
    PantographParams p;
    p.t_ramp_s = 1.0;
    p.v_max_m_s = 50.0;
    const auto panto = std::make_shared<Pantograph>(p);
    ClosedLoop loop = vsc2_loop(panto, 150.0, 0.8);
    loop.controller_schedules = {table("V", "speed", {0.0, 50.0}, {100.0, 200.0})};
    RunSettings rs = settings(1.5, 1e-4);
    rs.reference = 100.0;
    rs.decimation = 50;
    const MemorySink sink = run_ok(Simulator(loop, rs));
    const std::vector<double> t = sink.column("t"), u = sink.column("command");
    std::size_t checked = 0;
    for (std::size_t i = 0; i < t.size(); ++i)
      if (u[i] != 0.0) {
        EXPECT_NEAR(std::fabs(u[i]), 100.0 + 2.0 * panto->speed_m_s(t[i]), 1e-9) << t[i];
        ++checked;
      }
    EXPECT_GT(checked, t.size() / 2);
  }
}

TEST(GainSchedule, TheSimulatorRefusesWhatTheLawOrTheLoopCannotFollow) {
  const RunSettings rs = settings(0.1, 1e-3);
  ClosedLoop loop = vsc2_loop(double_integrator(), 5.0, 0.8);
  loop.controller_schedules = {table("V", "speed", {0.0, 1.0}, {1.0, 2.0})};
  EXPECT_TRUE(has(config_error_message([&] { Simulator(loop, rs); }),
                  "unknown signal \"speed\"; the signals of this loop: time, reference"));
  loop.controller_schedules = {table("lambda", "time", {0.0, 1.0}, {1.0, 2.0})};
  EXPECT_TRUE(
      has(config_error_message([&] { Simulator(loop, rs); }), "may follow a schedule: V, beta"));
  loop.controller_schedules = {table("V", "time", {0.0, 1.0}, {1.0, 2.0}),
                               table("V", "time", {0.0, 1.0}, {1.0, 3.0})};
  EXPECT_TRUE(has(config_error_message([&] { Simulator(loop, rs); }), "given twice"));
  loop.controller_schedules = {table("V", "time", {1.0, 0.0}, {1.0, 2.0})};
  EXPECT_TRUE(has(config_error_message([&] { Simulator(loop, rs); }), "strictly increasing"));
  loop.controller = std::make_shared<FirstOrderSmc>(FirstOrderSmcParams{});
  loop.controller_schedules = {table("phi", "time", {0.0, 1.0}, {1.0, 2.0})};
  EXPECT_TRUE(has(config_error_message([&] { Simulator(loop, rs); }), "may follow a schedule: K"));
  loop.controller = std::make_shared<Passive>(PassiveParams{});
  loop.controller_schedules = {table("u0", "time", {0.0, 1.0}, {1.0, 2.0})};
  EXPECT_TRUE(
      has(config_error_message([&] { Simulator(loop, rs); }), "may follow a schedule: none"));
}

}  // namespace
}  // namespace vsclab
