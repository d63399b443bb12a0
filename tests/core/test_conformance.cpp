// Conformance: every component of every registry of the built-in catalog, enumerated at run
// time (a new component is covered without touching this file), must
//  - build from its defaults, with consistent sizes and names;
//  - give finite, deterministic initial states, derivatives and outputs (blocks), or a finite,
//    repeatable command after reset (controllers);
//  - refuse an unknown parameter (its bad parameter values: test_conformance_params.cpp).
// Test names carry the registry and the component.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "../test_constants.h"
#include "conformance_test_support.h"
#include "vsclab/core/catalog.h"
#include "vsclab/core/error.h"
#include "vsclab/core/linearize.h"

namespace vsclab {
namespace {

using vsclab_test::kNaN;

/// Those of `components` whose defaults build (not a `table`, which needs its points).
std::vector<Component> with_defaults(std::vector<Component> components) {
  std::erase_if(components, [](const Component& c) {
    return c.kind == "sources" && catalog().sources.at(c.name).needs_parameters;
  });
  return components;
}

std::string component_test_name(const ::testing::TestParamInfo<Component>& info) {
  return sanitize(info.param.kind + "_" + info.param.name);
}

bool all_finite(const std::vector<double>& v) {
  for (double d : v)
    if (!std::isfinite(d)) return false;
  return true;
}

bool unique_nonempty(const std::vector<std::string>& names) {
  std::set<std::string> seen;
  for (const auto& n : names)
    if (n.empty() || !seen.insert(n).second) return false;
  return true;
}

// ---------------------------------------------------------------------------------------------
// Catalog entries (metadata)

class EntryConformance : public ::testing::TestWithParam<Component> {};

TEST_P(EntryConformance, DescriptionAndSchemaAreConsistent) {
  const Component& c = GetParam();
  const auto& specs = specs_of(c);
  std::vector<std::string> names;
  for (const auto& s : specs) names.push_back(s.name);
  EXPECT_TRUE(unique_nonempty(names)) << c << ": parameter names must be unique and non-empty";
  for (const auto& s : specs) {
    SCOPED_TRACE(s.name);
    EXPECT_FALSE(s.doc.empty()) << c << ": parameter " << s.name << " has no doc";
    // The default itself obeys the rule.
    EXPECT_NO_THROW(s.coerce(s.default_value, c.name))
        << c << ": default of " << s.name << " breaks " << s.rule();
    if (s.type == ::vsclab::ParamType::Choice) {
      EXPECT_FALSE(s.choices.empty()) << c << "." << s.name;
    }
  }
}

TEST_P(EntryConformance, ExplicitDefaultsAreAccepted) {
  // Passing every default explicitly through the factory (as a study file could) must work,
  // unless the component has no default (a table without points is refused).
  const Component& c = GetParam();
  ParamMap m;
  for (const auto& s : specs_of(c)) m.emplace(s.name, s.default_value);
  if (c.kind == "sources" && catalog().sources.at(c.name).needs_parameters) {
    EXPECT_THROW(make_any(c, m), ConfigError) << c;
  } else {
    EXPECT_NO_THROW(make_any(c, m)) << c;
  }
}

TEST_P(EntryConformance, UnknownParameterIsRefused) {
  const Component& c = GetParam();
  try {
    make_any(c, {{"no_such_parameter_xyz", 1.0}});
    ADD_FAILURE() << c << " accepted an unknown parameter";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_parameter_xyz"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(c.name), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(Conformance, EntryConformance, ::testing::ValuesIn(all_components()),
                         component_test_name);

TEST(ConformanceCatalog, EveryRegistryHasComponentsWithDescriptions) {
  const Catalog& c = catalog();
  auto check = [](const auto& registry) {
    EXPECT_FALSE(registry.entries().empty()) << registry.kind();
    for (const auto& [key, e] : registry.entries()) {
      EXPECT_EQ(key, e.name);
      EXPECT_FALSE(e.description.empty()) << registry.kind() << "/" << key;
      EXPECT_TRUE(static_cast<bool>(e.factory)) << registry.kind() << "/" << key;
    }
  };
  check(c.plants);
  check(c.actuators);
  check(c.filters);
  check(c.controllers);
  check(c.sources);
  check(c.surfaces);
}

// ---------------------------------------------------------------------------------------------
// Continuous blocks

class BlockConformance : public ::testing::TestWithParam<Component> {};

TEST_P(BlockConformance, DefaultsBuildWithConsistentSizes) {
  const Component& c = GetParam();
  std::unique_ptr<const ContinuousBlock> b;
  ASSERT_NO_THROW(b = make_block(c)) << c;
  ASSERT_TRUE(b);
  EXPECT_EQ(b->type_name(), c.name);
  EXPECT_GE(b->num_inputs(), 1) << c;
  EXPECT_GE(b->num_outputs(), 1) << c;
  EXPECT_GE(b->num_states(), 0) << c;
  const auto names = b->state_names();
  EXPECT_EQ(static_cast<int>(names.size()), b->num_states()) << c;
  EXPECT_TRUE(unique_nonempty(names)) << c << ": state names must be unique and non-empty";
  EXPECT_TRUE(unique_nonempty(b->aux_names())) << c << ": aux names must be unique and non-empty";
}

/// Everything a block computes at its defaults with zero input, at time t.
struct Evaluation {
  std::vector<double> x0, dx, y, aux;
};

Evaluation evaluate(const ContinuousBlock& b, double t) {
  Evaluation e;
  // Pre-filled with NaN: a block that leaves an entry unwritten is caught.
  e.x0.assign(b.num_states(), kNaN);
  b.initial_state(e.x0);
  const std::vector<double> u(b.num_inputs(), 0.0);
  e.dx.assign(b.num_states(), kNaN);
  b.derivatives(t, e.x0, u, e.dx);
  e.y.assign(b.num_outputs(), kNaN);
  b.output(t, e.x0, u, e.y);
  e.aux.assign(b.aux_names().size(), kNaN);
  b.aux(t, e.x0, u, e.aux);
  return e;
}

TEST_P(BlockConformance, EvaluationIsFiniteAndDeterministic) {
  const Component& c = GetParam();
  const auto b = make_block(c);
  const auto other = make_block(c);
  for (double t : {0.0, 0.37}) {
    SCOPED_TRACE(t);
    const Evaluation a = evaluate(*b, t);
    EXPECT_TRUE(all_finite(a.x0)) << c << ": initial_state";
    EXPECT_TRUE(all_finite(a.dx)) << c << ": derivatives";
    EXPECT_TRUE(all_finite(a.y)) << c << ": output";
    EXPECT_TRUE(all_finite(a.aux)) << c << ": aux";
    // Same object twice, and a second object from the same factory: bit-identical.
    for (const ContinuousBlock* again : {b.get(), other.get()}) {
      const Evaluation e = evaluate(*again, t);
      EXPECT_EQ(a.x0, e.x0) << c;
      EXPECT_EQ(a.dx, e.dx) << c;
      EXPECT_EQ(a.y, e.y) << c;
      EXPECT_EQ(a.aux, e.aux) << c;
    }
  }
}

TEST_P(BlockConformance, ExplicitDefaultsBuildTheSameBlock) {
  // Every default through a ParamValue and the factory's from_map, as a study file gives it,
  // builds the block the defaults build. (The spec's default is read from the struct's, by the
  // same member pointer, so the two cannot differ; what is checked is the round trip of each
  // parameter type.)
  const Component& c = GetParam();
  ParamMap m;
  for (const auto& s : specs_of(c)) m.emplace(s.name, s.default_value);
  const auto a = make_block(c), b = make_block(c, m);
  const Evaluation ea = evaluate(*a, 0.0), eb = evaluate(*b, 0.0);
  EXPECT_EQ(ea.x0, eb.x0) << c << ": the defaults given explicitly build another block";
  EXPECT_EQ(ea.dx, eb.dx) << c;
  EXPECT_EQ(ea.y, eb.y) << c;
}

TEST_P(BlockConformance, LinearisationAtTheInitialStateIsFinite) {
  const Component& c = GetParam();
  const auto b = make_block(c);
  std::vector<double> x0(b->num_states());
  b->initial_state(x0);
  const StateSpace ss = linearize(*b, 0.0, x0);
  EXPECT_TRUE(ss.A.allFinite() && ss.B.allFinite() && ss.C.allFinite() && ss.D.allFinite()) << c;
  EXPECT_EQ(ss.A.rows(), b->num_states());
  EXPECT_EQ(ss.B.cols(), b->num_inputs());
  EXPECT_EQ(ss.C.rows(), b->num_outputs());
  // A block that declares no direct feedthrough has D = 0.
  if (!b->direct_feedthrough()) {
    EXPECT_EQ(ss.D.cwiseAbs().maxCoeff(), 0.0) << c << ": D ≠ 0 without feedthrough";
  }
}

INSTANTIATE_TEST_SUITE_P(Conformance, BlockConformance, ::testing::ValuesIn(block_components()),
                         component_test_name);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(BlockConformance);

// ---------------------------------------------------------------------------------------------
// Controllers

class ControllerConformance : public ::testing::TestWithParam<Component> {
 protected:
  std::unique_ptr<const Controller> make() const {
    return catalog().controllers.create(GetParam().name);
  }
};

TEST_P(ControllerConformance, DefaultsBuildWithConsistentSizes) {
  const Component& c = GetParam();
  std::unique_ptr<const Controller> k;
  ASSERT_NO_THROW(k = make()) << c;
  EXPECT_EQ(k->type_name(), c.name);
  EXPECT_GE(k->num_inputs(), 1) << c;
  EXPECT_GE(k->num_outputs(), 1) << c;
  EXPECT_GE(k->memory_size(), 0) << c;
  EXPECT_GE(k->num_states(), 0) << c;
  EXPECT_EQ(static_cast<int>(k->memory_names().size()), k->memory_size()) << c;
  EXPECT_EQ(static_cast<int>(k->state_names().size()), k->num_states()) << c;
  EXPECT_TRUE(unique_nonempty(k->memory_names())) << c;
  EXPECT_TRUE(unique_nonempty(k->state_names())) << c;
}

/// Commands and memory after reset and a sequence of samples with a varying measurement.
struct Trace {
  std::vector<std::vector<double>> u, memory, dx;
};

Trace run_samples(const Controller& k, const std::vector<double>& memory_after_reset,
                  const std::vector<double>& x, int n) {
  Trace tr;
  std::vector<double> memory = memory_after_reset;
  const std::vector<double> ref(k.num_inputs(), 1.0);
  for (int i = 0; i < n; ++i) {
    const std::vector<double> meas(k.num_inputs(), 0.3 + 0.2 * std::sin(0.7 * i));
    const std::vector<double> sigma(k.num_inputs(), meas[0] - ref[0]);  // the default surface
    const ControllerSample s{1e-3 * i, 1e-3, meas, ref, sigma};
    std::vector<double> u(k.num_outputs(), kNaN);
    k.sample(s, memory, x, u);
    std::vector<double> dx(k.num_states(), kNaN);
    k.derivatives(s.t, x, meas, ref, u, dx);
    tr.u.push_back(u);
    tr.memory.push_back(memory);
    tr.dx.push_back(dx);
  }
  return tr;
}

TEST_P(ControllerConformance, ResetAndSampleAreFiniteAndRepeatable) {
  const Component& c = GetParam();
  const auto k = make();
  const std::vector<double> meas(k->num_inputs(), 0.3), ref(k->num_inputs(), 1.0);
  const std::vector<double> sigma(k->num_inputs(), 0.3 - 1.0);
  const ControllerSample first{0.0, 1e-3, meas, ref, sigma};
  // Pre-filled with NaN: reset must initialise all of its memory and states.
  std::vector<double> memory(k->memory_size(), kNaN), x(k->num_states(), kNaN);
  k->reset(first, memory, x);
  EXPECT_TRUE(all_finite(memory)) << c << ": reset left memory uninitialised";
  EXPECT_TRUE(all_finite(x)) << c << ": reset left states uninitialised";

  const Trace a = run_samples(*k, memory, x, 20);
  for (std::size_t i = 0; i < a.u.size(); ++i) {
    EXPECT_TRUE(all_finite(a.u[i])) << c << ": command at sample " << i;
    EXPECT_TRUE(all_finite(a.memory[i])) << c << ": memory at sample " << i;
    EXPECT_TRUE(all_finite(a.dx[i])) << c << ": state derivatives at sample " << i;
  }
  // From the same reset memory, the same commands (and another object agrees).
  const Trace b = run_samples(*k, memory, x, 20);
  const auto k2 = make();
  std::vector<double> memory2(k2->memory_size(), kNaN), x2(k2->num_states(), kNaN);
  k2->reset(first, memory2, x2);
  EXPECT_EQ(memory2, memory) << c;
  const Trace d = run_samples(*k2, memory2, x2, 20);
  EXPECT_EQ(a.u, b.u) << c;
  EXPECT_EQ(a.memory, b.memory) << c;
  EXPECT_EQ(a.u, d.u) << c;
}

INSTANTIATE_TEST_SUITE_P(Conformance, ControllerConformance,
                         ::testing::ValuesIn(controller_components()), component_test_name);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(ControllerConformance);

// ---------------------------------------------------------------------------------------------
// Sources and surfaces

class SourceConformance : public ::testing::TestWithParam<Component> {};

TEST_P(SourceConformance, DefaultsGiveAFiniteDeterministicSignal) {
  const auto src = catalog().sources.create(GetParam().name);
  EXPECT_EQ(src->type_name(), GetParam().name);
  EXPECT_GE(src->derivative_order(), 0);
  EXPECT_LE(src->derivative_order(), 2);
  for (double t : {-1.0, 0.0, 1e-3, 0.37, 2.5, 100.0}) {
    const SourceValue a = src->evaluate(t), b = src->evaluate(t);
    EXPECT_TRUE(std::isfinite(a.value) && std::isfinite(a.d1) && std::isfinite(a.d2))
        << "t = " << t;
    EXPECT_EQ(a.value, b.value) << "t = " << t;
    EXPECT_EQ(a.d1, b.d1) << "t = " << t;
    EXPECT_EQ(a.d2, b.d2) << "t = " << t;
    if (src->derivative_order() < 1) {
      EXPECT_EQ(a.d1, 0.0) << "t = " << t;
    }
    if (src->derivative_order() < 2) {
      EXPECT_EQ(a.d2, 0.0) << "t = " << t;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Conformance, SourceConformance,
                         ::testing::ValuesIn(with_defaults(source_components())),
                         component_test_name);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(SourceConformance);

class SurfaceConformance : public ::testing::TestWithParam<Component> {};

TEST_P(SurfaceConformance, DefaultsActOnOneChannelFinitelyAndRefuseTooFew) {
  const auto s = catalog().surfaces.create(GetParam().name);
  EXPECT_EQ(s->type_name(), GetParam().name);
  ASSERT_GE(s->num_outputs(), 1);
  EXPECT_NO_THROW(s->check_channels(1));  // the defaults fit a scalar loop
  const std::vector<double> y{0.7}, r{0.2};
  std::vector<double> a(static_cast<std::size_t>(s->num_outputs()), kNaN), b = a;
  s->evaluate(y, r, a);
  s->evaluate(y, r, b);
  EXPECT_TRUE(all_finite(a));
  EXPECT_EQ(a, b);
  EXPECT_THROW(s->check_channels(0), ConfigError);
}

INSTANTIATE_TEST_SUITE_P(Conformance, SurfaceConformance, ::testing::ValuesIn(surface_components()),
                         component_test_name);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(SurfaceConformance);

}  // namespace
}  // namespace vsclab
