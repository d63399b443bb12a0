// The lane path (lanes.h): for every block of the built-in catalog that has one, W instances
// with different parameters evaluated side by side give, lane by lane, the bits of each
// instance's own evaluate() (AVX2, 4 lanes, and AVX-512, 8 lanes, where the CPU has them);
// lanes that cannot share a pass (a different contact model) and blocks without a lane path
// give none.

#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "decay_blocks.h"
#include "lane_test_support.h"
#include "vsclab/core/catalog.h"
#include "vsclab/core/filter.h"
#include "vsclab/core/fused_block.h"
#include "vsclab/core/params.h"
#include "vsclab/studies/builtin.h"

namespace vsclab {

test::NamedDecay::NamedDecay(double a, double b) : Base("named_decay", 1, 1, 1, false) {
  set_coefficients(by_name(at<kB>(b), at<kA>(a)));  // by name, in any order
}
test::OwnDecay::OwnDecay(double a, double b) : Base("own_decay", 1, 1, 1, false), c_{a, b} {}

namespace {

using vsclab_test::pseudo_random;

/// The defaults of component `name` of `reg`, every real parameter scaled by 1 + 0.1 (lane + 1)
/// (lane 0: × 1.1), and one whose default is 0 set to 0.01 (lane + 1) (or its negative, as its
/// range allows) where the component still builds with it (the pantograph's b_c(s) ≥ 0 refuses
/// any b_c2 beside its b_c0 = b_c1): W components of one type that differ in their real
/// coefficients. List parameters keep their defaults.
template <class I>
ParamMap lane_params(const Registry<I>& reg, const std::string& name, int lane) {
  ParamMap m;
  std::vector<std::pair<std::string, double>> zero;
  for (const ParamSpec& s : reg.at(name).params)
    if (s.type == ParamType::Real) {
      const double d = std::get<double>(s.default_value), step = 0.01 * (lane + 1);
      if (d == 0.0) {
        if (s.range.contains(step) || s.range.contains(-step))
          zero.push_back({s.name, s.range.contains(step) ? step : -step});
        continue;
      }
      const double v = d * (1.0 + 0.1 * (lane + 1));
      if (s.range.contains(v)) m.emplace(s.name, v);
    }
  for (const auto& [key, v] : zero) {
    ParamMap with = m;
    with.insert_or_assign(key, v);
    try {
      reg.create(name, with);
      m = std::move(with);
    } catch (const ConfigError&) {
      // the component's own rules refuse it: this parameter keeps its default
    }
  }
  return m;
}

std::vector<LaneArch> archs() { return vsclab_test::lane_archs(); }

/// A block with calc() and no calc_t (a plug-in written the first way of fused_block.h): no lane
/// path. ẋ = u − x, y = x.
class CalcOnly final : public FusedBlock<CalcOnly, Filter> {
 public:
  CalcOnly() : Base("calc_only", 1, 1, 1, false) {}
  void calc(double, ConstSpan x, ConstSpan u, Span y, Span dx) const {
    if (!y.empty()) y[0] = x[0];
    if (!dx.empty()) dx[0] = u[0] - x[0];
  }
};

/// Evaluates W blocks through their lane path and one by one; returns how many blocks of the
/// registry had a lane path.
template <class I>
int check_registry(const Registry<I>& reg, LaneArch arch) {
  const int W = lane_width(arch);
  int with_lanes = 0;
  for (const auto& [name, e] : reg.entries()) {
    std::vector<std::unique_ptr<const I>> owned;
    std::vector<const ContinuousBlock*> lanes;
    for (int l = 0; l < W; ++l) {
      owned.push_back(reg.create(name, lane_params(reg, name, l)));
      lanes.push_back(owned.back().get());
    }
    const auto lb = lanes[0]->make_lanes(lanes, arch);
    if (!lb) continue;
    ++with_lanes;
    const auto ns = static_cast<std::size_t>(lanes[0]->num_states());
    const auto ni = static_cast<std::size_t>(lanes[0]->num_inputs());
    const auto no = static_cast<std::size_t>(lanes[0]->num_outputs());
    const auto w = static_cast<std::size_t>(W);
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      // Meaningful states (each lane's initial state, e.g. the pantograph's equilibrium), kicked.
      std::vector<double> x(ns * w), u(ni * w), y(no * w, -7.0), dx(ns * w, -7.0);
      for (std::size_t l = 0; l < w; ++l) {
        std::vector<double> x0(ns);
        lanes[l]->initial_state(x0);
        const auto kick = pseudo_random(ns, seed * 31 + l), in = pseudo_random(ni, seed * 7 + l);
        for (std::size_t i = 0; i < ns; ++i) x[i * w + l] = x0[i] + 1e-3 * kick[i];
        for (std::size_t i = 0; i < ni; ++i) u[i * w + l] = 10.0 * in[i];
      }
      const double t = 0.61 * static_cast<double>(seed);
      lb->evaluate(t, x.data(), u.data(), y.data(), dx.data());
      for (std::size_t l = 0; l < w; ++l) {
        std::vector<double> xl(ns), ul(ni), yl(no), dxl(ns);
        for (std::size_t i = 0; i < ns; ++i) xl[i] = x[i * w + l];
        for (std::size_t i = 0; i < ni; ++i) ul[i] = u[i * w + l];
        lanes[l]->evaluate(t, xl.data(), ul.data(), yl.data(), dxl.data());
        for (std::size_t i = 0; i < no; ++i)
          EXPECT_EQ(y[i * w + l], yl[i]) << name << " lane " << l << " output " << i;
        for (std::size_t i = 0; i < ns; ++i)
          EXPECT_EQ(dx[i * w + l], dxl[i]) << name << " lane " << l << " state " << i;
      }
    }
  }
  return with_lanes;
}

TEST(coreLanes, EveryLaneGivesItsBlocksOwnBits) {
  const Catalog cat = make_builtin_catalog();
  const auto all = archs();
  if (all.empty()) GTEST_SKIP() << "this CPU has no AVX2: every case runs in the scalar path";
  for (LaneArch arch : all) {
    SCOPED_TRACE(to_string(arch));
    EXPECT_EQ(check_registry(cat.plants, arch), 3);     // pantograph, msd, double integrator
    EXPECT_EQ(check_registry(cat.actuators, arch), 2);  // ideal_gain, second_order
    EXPECT_EQ(check_registry(cat.filters, arch), 3);    // integrator, lag, transfer_function
  }
}

/// The bits of a double (a NaN equals itself).
std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }

/// W laws of one type, lane l's with the parameters params(l), owned, and their pointers.
struct Laws {
  std::vector<std::unique_ptr<const Controller>> owned;
  std::vector<const Controller*> lanes;
};
template <class Params>
Laws make_laws(const Registry<Controller>& reg, const std::string& name, std::size_t w,
               Params params) {
  Laws out;
  for (std::size_t l = 0; l < w; ++l) {
    out.owned.push_back(reg.create(name, params(l)));
    out.lanes.push_back(out.owned.back().get());
  }
  return out;
}

/// The lane arrays of W laws' inputs, memory, states and outputs, for check_laws.
struct LawLanes {
  std::size_t w, ni, nm, ns, no, ng;
  std::vector<double> sigma, meas, ref, memory, gains, x, u, dx;
  LawLanes(const Controller& law, std::size_t lanes)
      : w(lanes),
        ni(static_cast<std::size_t>(law.num_inputs())),
        nm(static_cast<std::size_t>(law.memory_size())),
        ns(static_cast<std::size_t>(law.num_states())),
        no(static_cast<std::size_t>(law.num_outputs())),
        ng(law.schedulable_parameters().size()),
        sigma(ni * w),
        meas(ni * w),
        ref(ni * w),
        memory(nm * w),
        gains(ng * w),
        x(ns * w),
        u(no * w),
        dx(ns * w) {}
  std::vector<double> lane(const std::vector<double>& v, std::size_t n, std::size_t l) const {
    std::vector<double> out(n);
    for (std::size_t i = 0; i < n; ++i) out[i] = v[i * w + l];
    return out;
  }
};

/// Lane l of `a` against `law` sampled on its own (with its own memory and states), and the
/// derivatives of its states: the same bits.
void expect_lane_is_law(const Controller& law, const LawLanes& a, std::size_t l, bool scheduled,
                        std::vector<double>& own_memory, std::vector<double>& own_x,
                        const std::string& where) {
  const std::vector<double> sl = a.lane(a.sigma, a.ni, l), ml = a.lane(a.meas, a.ni, l),
                            rl = a.lane(a.ref, a.ni, l), gl = a.lane(a.gains, a.ng, l);
  std::vector<double> ul(a.no), dxl(a.ns);
  const ControllerSample cs{0.0, 1e-3, ml, rl, sl, scheduled ? ConstSpan(gl) : ConstSpan()};
  law.sample(cs, own_memory, own_x, ul);
  for (std::size_t i = 0; i < a.no; ++i)
    EXPECT_EQ(bits(a.u[i * a.w + l]), bits(ul[i])) << where << " lane " << l;
  for (std::size_t i = 0; i < a.nm; ++i)
    EXPECT_EQ(bits(a.memory[i * a.w + l]), bits(own_memory[i])) << where << " lane " << l;
  if (a.ns == 0) return;
  law.derivatives(0.0, own_x, ml, rl, ul, dxl);
  for (std::size_t i = 0; i < a.ns; ++i)
    EXPECT_EQ(bits(a.dx[i * a.w + l]), bits(dxl[i])) << where << " lane " << l << " state " << i;
}

/// Samples W laws of every law of the catalog with a lane sample through it and one by one, over
/// a sequence of sliding variables (or measurements, for a law on the measurement, against a
/// reference of each lane's own) with exact repeats (zero differences), sign changes, a zero
/// and a NaN, without and with scheduled gains (each lane's law's own values, scaled per step);
/// for a law with states, they are set from the same sequence and their derivatives compared.
/// Returns how many laws had a lane sample.
int check_laws(const Registry<Controller>& reg, LaneArch arch) {
  const int W = lane_width(arch);
  const auto w = static_cast<std::size_t>(W);
  int with_lanes = 0;
  for (const auto& [name, e] : reg.entries()) {
    const std::string law = name;  // (Clang 14 captures no structured binding)
    const Laws made = make_laws(reg, name, w, [&reg, &law](std::size_t l) {
      return lane_params(reg, law, static_cast<int>(l));
    });
    const std::vector<const Controller*>& laws = made.lanes;
    const auto lc = laws[0]->make_lanes(laws, arch);
    if (!lc) continue;
    ++with_lanes;
    for (const bool scheduled : {false, true}) {
      LawLanes a(*laws[0], w);
      std::vector<std::vector<double>> own_memory(w, std::vector<double>(a.nm)),
          own_x(w, std::vector<double>(a.ns));
      for (std::size_t l = 0; l < w; ++l) {  // each lane's memory from its law's reset
        std::vector<double> s0(a.ni, 0.25 * static_cast<double>(l + 1)), zero(a.ni, 0.0);
        laws[l]->reset({0.0, 1e-3, zero, zero, s0, {}}, own_memory[l], own_x[l]);
        for (std::size_t i = 0; i < a.nm; ++i) a.memory[i * w + l] = own_memory[l][i];
      }
      const std::vector<double> noise = pseudo_random(64 * w, scheduled ? 11 : 5);
      for (std::size_t k = 0; k < 64; ++k) {
        for (std::size_t l = 0; l < w; ++l) {
          double v = noise[k * w + l] * (k % 7 == 3 ? 0.0 : 1.0);
          if (k % 5 == 2 && k > 0) v = a.sigma[l];  // an exact repeat: a zero difference
          if (k == 40) v = std::nan("");
          for (std::size_t i = 0; i < a.ni; ++i) {
            a.sigma[i * w + l] = v;
            a.meas[i * w + l] = 100.0 + 50.0 * v;
            a.ref[i * w + l] = 100.0 + static_cast<double>(l);
          }
          for (std::size_t i = 0; i < a.ns; ++i)
            a.x[i * w + l] = own_x[l][i] = 3.0 * v * static_cast<double>(i + 1) - 0.5;
          const auto own = laws[l]->schedulable_parameters();
          for (std::size_t i = 0; i < a.ng; ++i)
            a.gains[i * w + l] = own[i].value * (1.0 + 0.01 * static_cast<double>(k % 3));
        }
        LaneSampleInputs in;
        in.sigma = a.sigma.data();
        in.measured = a.meas.data();
        in.reference = a.ref.data();
        in.gains = scheduled ? a.gains.data() : nullptr;
        in.states = a.ns > 0 ? a.x.data() : nullptr;
        in.period_s = 1e-3;
        lc->sample(in, a.memory.data(), a.u.data());
        if (a.ns > 0) lc->derivatives(in, a.x.data(), a.dx.data());
        for (std::size_t l = 0; l < w; ++l)
          expect_lane_is_law(*laws[l], a, l, scheduled, own_memory[l], own_x[l],
                             name + " step " + std::to_string(k));
      }
    }
  }
  return with_lanes;
}

TEST(coreLanes, EveryLaneGivesItsLawsOwnSample) {
  const Catalog cat = make_builtin_catalog();
  const auto all = archs();
  if (all.empty()) GTEST_SKIP() << "this CPU has no AVX2: every case runs in the scalar path";
  for (LaneArch arch : all) {
    SCOPED_TRACE(to_string(arch));
    // vsc2, smc1, super_twisting, pi, passive, hgo_vsc, smc1_implicit, super_twisting_implicit
    EXPECT_EQ(check_laws(cat.controllers, arch), 8);
  }
}

// The PI's lanes where its command saturates (u_max = 0, as the pantograph's studies set it),
// with both anti-windup choices among the lanes and measurements far on both sides of the
// reference: each lane's command and integral are its own law's, to the bit.
TEST(coreLanes, PiLanesSaturateAndHoldTheirIntegralAsTheirOwnLaws) {
  const Catalog cat = make_builtin_catalog();
  const auto all = archs();
  if (all.empty()) GTEST_SKIP() << "this CPU has no AVX2: every case runs in the scalar path";
  for (LaneArch arch : all) {
    SCOPED_TRACE(to_string(arch));
    const auto w = static_cast<std::size_t>(lane_width(arch));
    const Laws made = make_laws(cat.controllers, "pi", w, [](std::size_t l) {
      const double d = static_cast<double>(l);
      return ParamMap{
          {"kp", 0.3 + 0.1 * d}, {"ki", 100.0 + 10.0 * d},
          {"u0", -40.0},         {"u_min", -80.0},
          {"u_max", 0.0},        {"anti_windup", std::string(l % 2 == 0 ? "clamping" : "none")}};
    });
    const std::vector<const Controller*>& laws = made.lanes;
    const auto lc = laws[0]->make_lanes(laws, arch);
    ASSERT_NE(lc, nullptr);
    std::vector<double> meas(w), ref(w, 100.0), memory(w), u(w);
    std::vector<std::vector<double>> own(w, std::vector<double>(1));
    for (std::size_t l = 0; l < w; ++l) {
      std::vector<double> x;
      laws[l]->reset({0.0, 1e-3, ref, ref, {}, {}}, own[l], x);
      memory[l] = own[l][0];
    }
    int high = 0, low = 0, held = 0;
    for (int k = 0; k < 400; ++k) {
      for (std::size_t l = 0; l < w; ++l)
        meas[l] = 100.0 + 300.0 * std::sin(0.05 * k + static_cast<double>(l));
      LaneSampleInputs in;
      in.measured = meas.data();
      in.reference = ref.data();
      in.period_s = 1e-3;
      lc->sample(in, memory.data(), u.data());
      for (std::size_t l = 0; l < w; ++l) {
        std::vector<double> ul(1), x, ml{meas[l]}, rl{ref[l]};
        const double before = own[l][0];
        laws[l]->sample({0.0, 1e-3, ml, rl, {}, {}}, own[l], x, ul);
        EXPECT_EQ(bits(u[l]), bits(ul[0])) << "lane " << l << " step " << k;
        EXPECT_EQ(bits(memory[l]), bits(own[l][0])) << "lane " << l << " step " << k;
        high += ul[0] == 0.0;
        low += ul[0] == -80.0;
        held += own[l][0] == before && meas[l] != ref[l];
      }
    }
    // The run went through both limits, and the clamping lanes held their integral there.
    EXPECT_GT(high, 0);
    EXPECT_GT(low, 0);
    EXPECT_GT(held, 0);
  }
}

// The high-gain observer's lanes with their estimates clipped and both switching forms (μ = 0
// and μ > 0) among the lanes: each lane's command and observer derivatives are its own law's,
// to the bit.
TEST(coreLanes, HgoLanesClipTheirEstimatesAsTheirOwnLaws) {
  const Catalog cat = make_builtin_catalog();
  const auto all = archs();
  if (all.empty()) GTEST_SKIP() << "this CPU has no AVX2: every case runs in the scalar path";
  const std::vector<double> bounds{5.0, 500.0, 5e4};
  for (LaneArch arch : all) {
    SCOPED_TRACE(to_string(arch));
    const auto w = static_cast<std::size_t>(lane_width(arch));
    const Laws made = make_laws(cat.controllers, "hgo_vsc", w, [&bounds](std::size_t l) {
      const double d = static_cast<double>(l);
      return ParamMap{{"order", std::int64_t{3}},
                      {"sliding_poles", std::vector<double>{-60.0, -60.0 - d}},
                      {"epsilon_s", 3e-4},
                      {"K", 2.0 + d},
                      {"u0", -40.0},
                      {"mu", l % 2 == 0 ? 0.0 : 50.0},
                      {"estimate_bounds", bounds}};
    });
    const std::vector<const Controller*>& laws = made.lanes;
    const auto lc = laws[0]->make_lanes(laws, arch);
    ASSERT_NE(lc, nullptr);
    LawLanes a(*laws[0], w);
    std::vector<std::vector<double>> own_memory(w), own_x(w, std::vector<double>(3));
    int clipped = 0;
    for (int k = 0; k < 200; ++k) {
      for (std::size_t l = 0; l < w; ++l) {
        const double d = static_cast<double>(l);
        a.meas[l] = 100.0 + 20.0 * std::sin(0.1 * k + d);
        a.ref[l] = 100.0;
        for (std::size_t i = 0; i < 3; ++i) {
          const double v = 2.0 * bounds[i] * std::sin(0.07 * k * static_cast<double>(i + 1) + d);
          a.x[i * w + l] = own_x[l][i] = v;
          clipped += std::fabs(v) > bounds[i];
        }
      }
      LaneSampleInputs in;
      in.measured = a.meas.data();
      in.reference = a.ref.data();
      in.states = a.x.data();
      in.period_s = 1e-4;
      lc->sample(in, a.memory.data(), a.u.data());
      lc->derivatives(in, a.x.data(), a.dx.data());
      for (std::size_t l = 0; l < w; ++l)
        expect_lane_is_law(*laws[l], a, l, false, own_memory[l], own_x[l],
                           "step " + std::to_string(k));
    }
    EXPECT_GT(clipped, 0);
  }
}

TEST(coreLanes, LanesThatCannotSharePassGiveNone) {
  const Catalog cat = make_builtin_catalog();
  if (archs().empty()) GTEST_SKIP() << "no AVX2";
  std::vector<std::unique_ptr<const Plant>> owned;
  std::vector<const ContinuousBlock*> lanes;
  for (int l = 0; l < 4; ++l) {
    owned.push_back(cat.plants.create(
        "pantograph", {{"contact", std::string(l == 2 ? "bilateral" : "unilateral")}}));
    lanes.push_back(owned.back().get());
  }
  EXPECT_EQ(lanes[0]->make_lanes(lanes, LaneArch::Avx2), nullptr);  // lane 2 differs
  // Another type among the lanes, and a block without a lane path.
  const auto msd = cat.plants.create("mass_spring_damper");
  lanes[2] = msd.get();
  EXPECT_EQ(lanes[0]->make_lanes(lanes, LaneArch::Avx2), nullptr);
  const CalcOnly calc_only;
  std::vector<const ContinuousBlock*> calcs(4, &calc_only);
  EXPECT_EQ(calc_only.make_lanes(calcs, LaneArch::Avx2), nullptr);
  EXPECT_EQ(lane_width(LaneArch::Avx2), 4);
  EXPECT_EQ(lane_width(LaneArch::Avx512), 8);
  EXPECT_EQ(lane_width(LaneArch::Scalar), 1);
}

/// Each block of `owned` (W of one type, with different coefficients) through the lanes of
/// `arch` and on its own: the same bits; and its exact Jacobians (the dual path).
template <class B>
void check_decay_blocks(const std::vector<std::unique_ptr<const B>>& owned, LaneArch arch) {
  std::vector<const ContinuousBlock*> lanes;
  for (const auto& b : owned) lanes.push_back(b.get());
  const auto w = owned.size();
  const auto lb = lanes[0]->make_lanes(lanes, arch);
  ASSERT_NE(lb, nullptr) << "no lane path";
  std::vector<double> x(w), u(w), y(w, -7.0), dx(w, -7.0);
  for (std::size_t l = 0; l < w; ++l) x[l] = 0.1 * static_cast<double>(l + 1), u[l] = 0.4 - x[l];
  lb->evaluate(0.0, x.data(), u.data(), y.data(), dx.data());
  for (std::size_t l = 0; l < w; ++l) {
    double yl = -1.0, dxl = -1.0;
    lanes[l]->evaluate(0.0, &x[l], &u[l], &yl, &dxl);
    EXPECT_EQ(y[l], yl) << "lane " << l;
    EXPECT_EQ(dx[l], dxl) << "lane " << l;
    const double a = 3.0 + static_cast<double>(l), b = 0.5 * static_cast<double>(l + 1);
    EXPECT_EQ(dxl, a * u[l] - b * x[l]) << "lane " << l;  // its own coefficients
    std::array<double, 1> A{}, Bm{}, C{}, D{-1.0};
    ASSERT_TRUE(lanes[l]->jacobians(0.0, ConstSpan(&x[l], 1), ConstSpan(&u[l], 1), {A, Bm, C, D}));
    EXPECT_EQ(A[0], -b);
    EXPECT_EQ(Bm[0], a);
    EXPECT_EQ(C[0], 1.0);
    EXPECT_EQ(D[0], 0.0);
  }
}

// A block whose coefficients come from LaneCoefficients, and the same block declaring kLanes, the
// Coefficients alias and their storage itself: both have lanes with their scalar bits (through
// the units that vsclab_lane_components writes) and exact Jacobians.
TEST(coreLanes, ABlockWithLaneCoefficientsOrItsOwnDeclarationsHasLanesAndExactJacobians) {
  const auto all = archs();
  if (all.empty()) GTEST_SKIP() << "this CPU has no AVX2: every case runs in the scalar path";
  for (LaneArch arch : all) {
    SCOPED_TRACE(to_string(arch));
    std::vector<std::unique_ptr<const test::NamedDecay>> named;
    std::vector<std::unique_ptr<const test::OwnDecay>> own;
    for (int l = 0; l < lane_width(arch); ++l) {
      const double a = 3.0 + l, b = 0.5 * (l + 1);
      named.push_back(std::make_unique<const test::NamedDecay>(a, b));
      own.push_back(std::make_unique<const test::OwnDecay>(a, b));
    }
    EXPECT_EQ(named[1]->coefficients(), (std::array<double, 2>{4.0, 1.0}));
    check_decay_blocks(named, arch);
    check_decay_blocks(own, arch);
  }
}

}  // namespace
}  // namespace vsclab
