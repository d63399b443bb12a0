// Conformance of the coefficients (coefficients.h): for every component of the catalog with a
// lane path, the registry's coefficients of a parameter map (Entry::coefficients.of_params,
// built without the component) must be the bits of the component built from that map
// (of_component), and for a block so must its initial state (Entry::initial_state_of against
// ContinuousBlock::initial_state); both must be refused, with the factory's own message,
// wherever the factory refuses the map: for the defaults, for each parameter moved off its
// default, for a few keys moved together, and for each check a constructor makes beyond its
// schema's fields. Both ways call the component's coefficients_of: what this catches is a
// constructor that changes its numbers after it, a check left in the constructor, or an entry
// wired to another function; the formulas themselves are vouched for by the committed results,
// which regenerate byte-identical.

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <variant>
#include <vector>

#include "conformance_test_support.h"
#include "vsclab/core/error.h"

namespace vsclab {
namespace {

/// What one map gives: the coefficients and, for a block, the initial state; or the message of
/// the ConfigError that refused it.
struct Outcome {
  std::optional<std::vector<double>> coefficients;
  std::optional<std::vector<double>> initial_state;  ///< a block's
  std::string refused;
  std::string state_refused;  ///< from_params: the message of initial_state_of's refusal
};

/// The component built by the factory from `m`: its coefficients (of_component) and, for a
/// block, its initial state.
Outcome from_component(const Component& c, const ParamMap& m) {
  return with_registry(c, [&](const auto& r) {
    const auto& entry = r.at(c.name);
    Outcome out;
    try {
      const auto built = entry.factory(m);
      out.coefficients = entry.coefficients.of_component(*built);
      if constexpr (requires(Span x0) { built->initial_state(x0); }) {
        std::vector<double> x0(static_cast<std::size_t>(built->num_states()));
        built->initial_state(x0);
        out.initial_state = x0;
      }
    } catch (const ConfigError& e) {
      out.refused = e.what();
    }
    return out;
  });
}

/// The registry's coefficients of `m` and, for a block, its initial state (num_states entries),
/// without building the component.
Outcome from_params(const Component& c, const ParamMap& m, std::size_t num_states) {
  return with_registry(c, [&](const auto& r) {
    const auto& entry = r.at(c.name);
    Outcome out;
    try {
      out.coefficients = entry.coefficients.of_params(m);
    } catch (const ConfigError& e) {
      out.refused = e.what();
    }
    if (entry.initial_state_of) {
      try {
        std::vector<double> x0(num_states);
        entry.initial_state_of(m, x0);
        out.initial_state = x0;
      } catch (const ConfigError& e) {
        out.state_refused = e.what();
      }
    }
    return out;
  });
}

bool has_coefficients(const Component& c) {
  return with_registry(c, [&](const auto& r) {
    const auto& access = r.at(c.name).coefficients;
    return static_cast<bool>(access.of_params) && static_cast<bool>(access.of_component);
  });
}

std::vector<Component> lane_components() {
  std::vector<Component> out;
  for (const Component& c : all_components())
    if (has_coefficients(c)) out.push_back(c);
  return out;
}

/// The same bits, coefficient for coefficient (NaN and ±0 told apart).
::testing::AssertionResult same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size())
    return ::testing::AssertionFailure() << a.size() << " against " << b.size() << " coefficients";
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::bit_cast<std::uint64_t>(a[i]) != std::bit_cast<std::uint64_t>(b[i]))
      return ::testing::AssertionFailure()
             << "coefficient " << i << ": " << a[i] << " against " << b[i];
  return ::testing::AssertionSuccess();
}

/// Whether the two ways agree on `m`; returns whether the factory built the component.
bool expect_agree(const Component& c, const ParamMap& m, const std::string& what) {
  SCOPED_TRACE(what);
  const Outcome built = from_component(c, m);
  // Where the factory refuses, the block's size is unknown: room for any (what a refusal
  // leaves unwritten).
  const std::size_t num_states = built.initial_state ? built.initial_state->size() : 64;
  const Outcome computed = from_params(c, m, num_states);
  const bool is_block = c.kind == "plants" || c.kind == "actuators" || c.kind == "filters";
  EXPECT_EQ(computed.initial_state || !computed.state_refused.empty(), is_block)
      << "the entry of a block with a lane path has initial_state_of, and only such an entry";
  if (built.coefficients) {
    EXPECT_TRUE(computed.coefficients)
        << "of_params refused what the factory built: " << computed.refused;
    if (computed.coefficients) {
      EXPECT_TRUE(same_bits(*computed.coefficients, *built.coefficients));
    }
    if (is_block) {
      EXPECT_TRUE(computed.initial_state)
          << "initial_state_of refused what the factory built: " << computed.state_refused;
      if (computed.initial_state && built.initial_state) {
        EXPECT_TRUE(same_bits(*computed.initial_state, *built.initial_state)) << "initial state";
      }
    }
    return true;
  }
  EXPECT_FALSE(computed.coefficients)
      << "of_params accepted what the factory refused: " << built.refused;
  EXPECT_EQ(computed.refused, built.refused);
  if (is_block) {
    EXPECT_FALSE(computed.initial_state) << "initial_state_of accepted what the factory refused";
    EXPECT_EQ(computed.state_refused, built.refused);
  }
  return false;
}

/// A value of `s` other than its default and inside its range, where one is found: a real
/// scaled and shifted, an integer one up or down, each element of a list scaled, each other
/// choice.
std::vector<std::pair<std::string, ParamValue>> moved_values(const ParamSpec& s) {
  std::vector<std::pair<std::string, ParamValue>> out;
  const auto first_inside = [&](double d, std::initializer_list<double> candidates) {
    for (double v : candidates)
      if (v != d && s.range.contains(v)) return std::optional<double>(v);
    return std::optional<double>();
  };
  switch (s.type) {
    case ParamType::Real: {
      const double d = std::get<double>(s.default_value);
      if (auto v = first_inside(d, {1.25 * d + 0.5, 0.75 * d, -1.25 * d - 0.5, 0.5 * d + 0.25}))
        out.emplace_back("moved", *v);
      break;
    }
    case ParamType::Integer: {
      const auto d = std::get<std::int64_t>(s.default_value);
      for (const std::int64_t v : {d + 1, d - 1})
        if (s.range.contains(static_cast<double>(v)))
          out.emplace_back(v > d ? "one_up" : "one_down", v);
      break;
    }
    case ParamType::RealList: {
      auto v = std::get<std::vector<double>>(s.default_value);
      bool inside = !v.empty();
      for (double& e : v) inside = inside && s.range.contains(e = 1.25 * e + 0.5);
      if (inside) out.emplace_back("scaled", v);
      break;
    }
    case ParamType::Choice:
      for (const std::string& choice : s.choices)
        if (choice != std::get<std::string>(s.default_value)) out.emplace_back(choice, choice);
      break;
    case ParamType::Bool:
      out.emplace_back("flipped", !std::get<bool>(s.default_value));
      break;
    case ParamType::Path:
      break;
  }
  return out;
}

class CoefficientConformance : public ::testing::TestWithParam<Component> {};

TEST_P(CoefficientConformance, TheDefaultsGiveTheBuiltComponentsBits) {
  EXPECT_TRUE(expect_agree(GetParam(), {}, "defaults")) << "the defaults do not build";
}

TEST_P(CoefficientConformance, EachParameterMovedGivesTheBuiltComponentsBitsOrItsRefusal) {
  const Component& c = GetParam();
  int moved = 0, built = 0;
  for (const ParamSpec& s : specs_of(c))
    for (const auto& [label, value] : moved_values(s)) {
      ++moved;
      built += expect_agree(c, {{s.name, value}}, s.name + " " + label + " = " + to_string(value));
    }
  // Every lane component has a parameter whose move still builds (a law's u0, a block's gain or
  // time constant, the error surface's channel): the comparisons above are not all refusals.
  EXPECT_GT(built, 0) << moved << " values tried";
}

INSTANTIATE_TEST_SUITE_P(Conformance, CoefficientConformance,
                         ::testing::ValuesIn(lane_components()),
                         [](const ::testing::TestParamInfo<Component>& info) {
                           return sanitize(info.param.kind + "_" + info.param.name);
                         });
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(CoefficientConformance);

TEST(ConformanceCoefficients, EveryBuiltInComponentWithALanePathHasThem) {
  // The built-in components written with calc_t, sample_t, sigma_t or signal_t (fused_block.h,
  // lanes.h): each must give the registry its coefficients (add_component refuses to compile a
  // lane component without coefficients_of). The others run in the scalar path only.
  const std::set<std::string> expected{"plants/mass_spring_damper",
                                       "plants/pantograph",
                                       "plants/double_integrator",
                                       "actuators/ideal_gain",
                                       "actuators/second_order",
                                       "filters/first_order_lag",
                                       "filters/integrator",
                                       "filters/transfer_function",
                                       "controllers/vsc2",
                                       "controllers/pi",
                                       "controllers/passive",
                                       "controllers/smc1",
                                       "controllers/smc1_implicit",
                                       "controllers/super_twisting",
                                       "controllers/super_twisting_implicit",
                                       "controllers/hgo_vsc",
                                       "sources/constant",
                                       "sources/step",
                                       "sources/ramp",
                                       "sources/sine",
                                       "sources/chirp",
                                       "sources/square",
                                       "surfaces/error",
                                       "surfaces/linear"};
  std::set<std::string> found;
  for (const Component& c : lane_components())
    if (with_registry(c, [&](const auto& r) { return r.at(c.name).origin == "built-in"; }))
      found.insert(c.kind + "/" + c.name);
  EXPECT_EQ(found, expected);
}

/// A parameter map of one component, named for the test.
struct MapCase {
  Component component;
  std::string label;
  ParamMap params;
};

/// Parameter sets that pass every field's own range but that the factory refuses: one rule
/// between keys of a schema (the PI's) and the checks components make themselves.
std::vector<MapCase> refused_cases() {
  return {
      {{"plants", "pantograph"}, "mass_vanishes", {{"mc1_kg", 1000.0}}},
      {{"plants", "pantograph"}, "damping_negative", {{"bc2_N_s_per_m", 1000.0}}},
      {{"plants", "pantograph"}, "stiffness_vanishes", {{"kc1_N_per_m", 1.0e9}}},
      {{"plants", "pantograph"}, "no_contact_at_equilibrium", {{"initial_wire_force_N", -1.0e6}}},
      {{"controllers", "hgo_vsc"}, "alphas_size", {{"observer_alphas", std::vector{1.0}}}},
      {{"controllers", "hgo_vsc"}, "poles_size", {{"sliding_poles", std::vector<double>{}}}},
      {{"controllers", "hgo_vsc"}, "bounds_size", {{"estimate_bounds", std::vector{1.0}}}},
      {{"controllers", "hgo_vsc"}, "order_without_poles", {{"order", std::int64_t{3}}}},
      {{"filters", "transfer_function"}, "leading_zero", {{"denominator", std::vector{0.0, 1.0}}}},
      {{"filters", "transfer_function"},
       "improper",
       {{"numerator", std::vector{1.0, 2.0, 3.0}}, {"denominator", std::vector{1.0, 1.0}}}},
      {{"controllers", "pi"}, "limits_crossed", {{"u_min", 10.0}, {"u_max", 1.0}}},
  };
}

/// Parameter sets that build only with several keys moved together, which the one-key moves
/// above never reach: the pantograph's custom initial state and its bilateral equilibrium, the
/// HGO-VSC at orders 1 and 3, a transfer function of order 3.
std::vector<MapCase> combined_cases() {
  return {
      {{"plants", "pantograph"},
       "custom_initial_state",
       {{"initial_state", std::string("custom")},
        {"z0", std::vector{0.01, -0.2, 0.03, 0.4, 0.05, -0.6}}}},
      {{"plants", "pantograph"},
       "bilateral_equilibrium_at_a_support",
       {{"contact", std::string("bilateral")}, {"s0_m", 0.0}, {"initial_wire_force_N", -80.0}}},
      {{"controllers", "hgo_vsc"},
       "order_1",
       {{"order", std::int64_t{1}}, {"sliding_poles", std::vector<double>{}}}},
      {{"controllers", "hgo_vsc"},
       "order_3",
       {{"order", std::int64_t{3}},
        {"sliding_poles", std::vector{-30.0, -70.0}},
        {"observer_alphas", std::vector{3.0, 3.5, 1.25}},
        {"estimate_bounds", std::vector{1.0, 2.0, 3.0}}}},
      {{"filters", "transfer_function"},
       "order_3",
       {{"numerator", std::vector{2.0, 0.5, 3.0}},
        {"denominator", std::vector{4.0, 1.0, 2.0, 5.0}}}},
  };
}

std::string map_case_name(const ::testing::TestParamInfo<MapCase>& info) {
  return sanitize(info.param.component.name + "_" + info.param.label);
}

class CoefficientRefusals : public ::testing::TestWithParam<MapCase> {};

TEST_P(CoefficientRefusals, AreTheFactorysOwn) {
  const MapCase& mc = GetParam();
  ASSERT_TRUE(has_coefficients(mc.component));
  const Outcome built = from_component(mc.component, mc.params);
  ASSERT_FALSE(built.coefficients) << "the case's premise: the factory refuses it";
  EXPECT_FALSE(expect_agree(mc.component, mc.params, mc.label));
}

INSTANTIATE_TEST_SUITE_P(Conformance, CoefficientRefusals, ::testing::ValuesIn(refused_cases()),
                         map_case_name);

class CoefficientCombinations : public ::testing::TestWithParam<MapCase> {};

TEST_P(CoefficientCombinations, GiveTheBuiltComponentsBits) {
  const MapCase& mc = GetParam();
  ASSERT_TRUE(has_coefficients(mc.component));
  const Outcome built = from_component(mc.component, mc.params);
  ASSERT_TRUE(built.coefficients) << "the case's premise: the factory builds it: " << built.refused;
  EXPECT_TRUE(expect_agree(mc.component, mc.params, mc.label));
  // Not the defaults' numbers: the keys moved them.
  const Outcome defaults = from_component(mc.component, {});
  EXPECT_FALSE(same_bits(*built.coefficients, *defaults.coefficients) &&
               same_bits(built.initial_state.value_or(std::vector<double>{}),
                         defaults.initial_state.value_or(std::vector<double>{})));
}

INSTANTIATE_TEST_SUITE_P(Conformance, CoefficientCombinations,
                         ::testing::ValuesIn(combined_cases()), map_case_name);

}  // namespace
}  // namespace vsclab
