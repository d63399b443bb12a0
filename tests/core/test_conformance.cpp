// Conformance: every component of every registry of the built-in catalog, enumerated at run
// time (a new component is covered without touching this file), must
//  - build from its defaults, with consistent sizes and names;
//  - give finite, deterministic initial states, derivatives and outputs (blocks), or a finite,
//    repeatable command after reset (controllers);
//  - refuse every out-of-range, non-finite or ill-typed parameter value with a ConfigError that
//    names the parameter (one test per component, parameter and kind of bad value).
// Test names carry the registry, the component and the parameter.

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>
#include <ostream>
#include <set>
#include <string>
#include <vector>

#include "../test_constants.h"
#include "vsclab/core/catalog.h"
#include "vsclab/core/error.h"
#include "vsclab/core/linearize.h"
#include "vsclab/core/plugin.h"
#include "vsclab/studies/builtin.h"

namespace vsclab {
namespace {

/// The built-in catalog plus the plug-ins named in VSCLAB_PLUGINS (paths separated by ':'), so a
/// plug-in author can run this conformance suite on their own components:
///   VSCLAB_PLUGINS=./libtwisting.so build/tests/core/test_conformance
const Catalog& catalog() {
  static const Catalog c = [] {
    Catalog cat = make_builtin_catalog();
    if (const char* env = std::getenv("VSCLAB_PLUGINS")) {
      std::string list(env);
      std::size_t start = 0;
      while (start <= list.size()) {
        const std::size_t end = list.find(':', start);
        const std::string path =
            list.substr(start, end == std::string::npos ? std::string::npos : end - start);
        if (!path.empty()) {
          try {
            load_plugin(path, cat);
          } catch (const ConfigError& e) {
            std::fprintf(stderr, "VSCLAB_PLUGINS: %s\n", e.what());
            std::exit(2);
          }
        }
        if (end == std::string::npos) break;
        start = end + 1;
      }
    }
    return cat;
  }();
  return c;
}

using vsclab_test::kInf;
using vsclab_test::kNaN;

// ---------------------------------------------------------------------------------------------
// Enumeration

struct Component {
  std::string kind;  ///< registry kind: "plants", "actuators", "filters", "controllers"
  std::string name;
};

std::ostream& operator<<(std::ostream& os, const Component& c) {
  return os << c.kind << "/" << c.name;
}

template <class I>
void collect(const Registry<I>& r, std::vector<Component>& out) {
  for (const auto& kv : r.entries()) out.push_back({r.kind(), kv.first});
}

std::vector<Component> block_components() {
  const Catalog& c = catalog();
  std::vector<Component> out;
  collect(c.plants, out);
  collect(c.actuators, out);
  collect(c.filters, out);
  return out;
}

std::vector<Component> controller_components() {
  std::vector<Component> out;
  collect(catalog().controllers, out);
  return out;
}

/// Sources and surfaces built from their parameters (not a composite such as `sum`).
template <class I>
void collect_parametric(const Registry<I>& r, std::vector<Component>& out) {
  for (const auto& kv : r.entries())
    if (!kv.second.composite) out.push_back({r.kind(), kv.first});
}

/// Those of `components` whose defaults build (not a `table`, which needs its points).
std::vector<Component> with_defaults(std::vector<Component> components) {
  std::erase_if(components, [](const Component& c) {
    return c.kind == "sources" && catalog().sources.at(c.name).needs_parameters;
  });
  return components;
}

std::vector<Component> source_components() {
  std::vector<Component> out;
  collect_parametric(catalog().sources, out);
  return out;
}

std::vector<Component> surface_components() {
  std::vector<Component> out;
  collect_parametric(catalog().surfaces, out);
  return out;
}

std::vector<Component> all_components() {
  auto out = block_components();
  for (const auto& more : {controller_components(), source_components(), surface_components()})
    out.insert(out.end(), more.begin(), more.end());
  return out;
}

std::string sanitize(const std::string& s) {
  std::string out;
  for (char ch : s) out += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
  return out;
}

std::string component_test_name(const ::testing::TestParamInfo<Component>& info) {
  return sanitize(info.param.kind + "_" + info.param.name);
}

const std::vector<ParamSpec>& specs_of(const Component& c) {
  const Catalog& cat = catalog();
  if (c.kind == "plants") return cat.plants.at(c.name).params;
  if (c.kind == "actuators") return cat.actuators.at(c.name).params;
  if (c.kind == "filters") return cat.filters.at(c.name).params;
  if (c.kind == "sources") return cat.sources.at(c.name).params;
  if (c.kind == "surfaces") return cat.surfaces.at(c.name).params;
  return cat.controllers.at(c.name).params;
}

std::unique_ptr<const ContinuousBlock> make_block(const Component& c, const ParamMap& m = {}) {
  const Catalog& cat = catalog();
  if (c.kind == "plants") return cat.plants.create(c.name, m);
  if (c.kind == "actuators") return cat.actuators.create(c.name, m);
  if (c.kind == "filters") return cat.filters.create(c.name, m);
  throw std::logic_error("not a block kind: " + c.kind);
}

/// Builds any component (the result is discarded).
void make_any(const Component& c, const ParamMap& m) {
  if (c.kind == "controllers")
    catalog().controllers.create(c.name, m);
  else if (c.kind == "sources")
    catalog().sources.create(c.name, m);
  else if (c.kind == "surfaces")
    catalog().surfaces.create(c.name, m);
  else
    make_block(c, m);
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
  EXPECT_FALSE(c.plants.entries().empty());
  EXPECT_FALSE(c.actuators.entries().empty());
  EXPECT_FALSE(c.filters.entries().empty());
  EXPECT_FALSE(c.controllers.entries().empty());
  auto check = [](const auto& registry) {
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
  const Component& c = GetParam();
  ParamMap m;
  for (const auto& s : specs_of(c)) m.emplace(s.name, s.default_value);
  const auto a = make_block(c), b = make_block(c, m);
  const Evaluation ea = evaluate(*a, 0.0), eb = evaluate(*b, 0.0);
  EXPECT_EQ(ea.x0, eb.x0) << c << ": the spec defaults differ from the struct defaults";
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

// ---------------------------------------------------------------------------------------------
// Parameter rules: one case per component, parameter and kind of bad value

struct ParamCase {
  Component component;
  std::string param;
  std::string label;  ///< what is wrong: below_lo, above_hi, nan, inf, typo, too_short, ...
  ParamValue bad;
};

std::ostream& operator<<(std::ostream& os, const ParamCase& p) {
  return os << p.component << " " << p.param << " = " << to_string(p.bad) << " (" << p.label << ")";
}

/// The closest value outside the range below lo / above hi (lo or hi itself for an open end).
double just_below(const Range& r) { return r.lo_open ? r.lo : std::nextafter(r.lo, -kInf); }
double just_above(const Range& r) { return r.hi_open ? r.hi : std::nextafter(r.hi, kInf); }

/// Bad values for one spec. Every one must be refused by spec.coerce (checked by the test).
std::vector<std::pair<std::string, ParamValue>> bad_values(const ParamSpec& s) {
  std::vector<std::pair<std::string, ParamValue>> out;
  const Range& r = s.range;
  switch (s.type) {
    case ::vsclab::ParamType::Real:
      out.emplace_back("nan", kNaN);
      if (!r.allow_infinite)
        out.emplace_back("plus_inf", kInf), out.emplace_back("minus_inf", -kInf);
      if (!std::isinf(r.lo)) out.emplace_back("below_lo", just_below(r));
      if (!std::isinf(r.hi)) out.emplace_back("above_hi", just_above(r));
      out.emplace_back("wrong_type", std::string("1"));
      break;
    case ::vsclab::ParamType::Integer: {
      if (!std::isinf(r.lo)) {
        double v = std::floor(r.lo);
        if (r.contains(v)) v -= 1;
        out.emplace_back("below_lo", static_cast<std::int64_t>(v));
      }
      if (!std::isinf(r.hi)) {
        double v = std::ceil(r.hi);
        if (r.contains(v)) v += 1;
        out.emplace_back("above_hi", static_cast<std::int64_t>(v));
      }
      out.emplace_back("fractional", 1.5);
      out.emplace_back("nan", kNaN);
      break;
    }
    case ::vsclab::ParamType::Bool:
      out.emplace_back("wrong_type", std::string("yes"));
      break;
    case ::vsclab::ParamType::Path:
      out.emplace_back("wrong_type", 1.0);
      break;
    case ::vsclab::ParamType::Choice:
      if (!s.choices.empty()) out.emplace_back("typo", s.choices.front() + "x");
      out.emplace_back("unknown_option", std::string("definitely_not_an_option"));
      out.emplace_back("wrong_type", 1.0);
      break;
    case ::vsclab::ParamType::RealList: {
      const auto& def = std::get<std::vector<double>>(s.default_value);
      const double fill = def.empty() ? 0.0 : def.front();
      if (s.min_size > 0)
        out.emplace_back("too_short",
                         std::vector<double>(def.begin(), def.begin() + (s.min_size - 1)));
      if (s.max_size != std::numeric_limits<std::size_t>::max() && r.contains(fill)) {
        std::vector<double> v = def;
        v.resize(s.max_size + 1, fill);
        out.emplace_back("too_long", v);
      }
      auto with_first = [&](double bad) {
        std::vector<double> v = def;
        if (v.empty()) v.assign(std::max<std::size_t>(s.min_size, 1), fill);
        v.front() = bad;
        return v;
      };
      out.emplace_back("nan_element", with_first(kNaN));
      if (!r.allow_infinite) out.emplace_back("inf_element", with_first(kInf));
      if (!std::isinf(r.lo)) out.emplace_back("element_below_lo", with_first(just_below(r)));
      if (!std::isinf(r.hi)) out.emplace_back("element_above_hi", with_first(just_above(r)));
      out.emplace_back("wrong_type", std::string("[1, 2]"));
      break;
    }
  }
  return out;
}

std::vector<ParamCase> param_cases() {
  std::vector<ParamCase> out;
  for (const Component& c : all_components())
    for (const ParamSpec& s : specs_of(c))
      for (auto& [label, value] : bad_values(s)) out.push_back({c, s.name, label, value});
  return out;
}

class ParamConformance : public ::testing::TestWithParam<ParamCase> {};

TEST_P(ParamConformance, BadValueIsRefusedNamingTheParameter) {
  const ParamCase& p = GetParam();
  SCOPED_TRACE(::testing::PrintToString(p));
  // The generator's premise: the schema itself refuses the value.
  const auto& specs = specs_of(p.component);
  const auto spec = std::find_if(specs.begin(), specs.end(),
                                 [&](const ParamSpec& s) { return s.name == p.param; });
  ASSERT_NE(spec, specs.end());
  EXPECT_THROW(spec->coerce(p.bad, p.component.name), ConfigError) << "rule " << spec->rule();
  // The factory refuses it too, with a message that names the component and the parameter.
  try {
    make_any(p.component, {{p.param, p.bad}});
    ADD_FAILURE() << p.component << " accepted " << p.param << " = " << to_string(p.bad) << " ("
                  << p.label << "; rule: " << spec->rule() << ")";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(p.param), std::string::npos) << "message does not name the parameter: " << m;
    EXPECT_NE(m.find(p.component.name), std::string::npos)
        << "message does not name the component: " << m;
    if (p.label == "typo") {
      EXPECT_NE(m.find("did you mean"), std::string::npos) << m;
    }
  } catch (const std::exception& e) {
    ADD_FAILURE() << p.component << "." << p.param << ": not a ConfigError: " << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(Conformance, ParamConformance, ::testing::ValuesIn(param_cases()),
                         [](const ::testing::TestParamInfo<ParamCase>& info) {
                           const auto& p = info.param;
                           return sanitize(p.component.kind + "_" + p.component.name + "__" +
                                           p.param + "__" + p.label);
                         });
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(ParamConformance);

TEST(ConformanceParams, EverySpecHasBadValueCases) {
  // Guards the generator: each parameter of each component gets at least one case, and every
  // Real parameter at least the NaN case.
  const auto cases = param_cases();
  for (const Component& c : all_components()) {
    for (const ParamSpec& s : specs_of(c)) {
      int n = 0;
      bool nan = false;
      for (const auto& p : cases) {
        if (p.component.kind == c.kind && p.component.name == c.name && p.param == s.name) {
          ++n;
          nan = nan || p.label == "nan";
        }
      }
      EXPECT_GT(n, 0) << c << "." << s.name;
      if (s.type == ::vsclab::ParamType::Real) {
        EXPECT_TRUE(nan) << c << "." << s.name;
      }
    }
  }
}

}  // namespace
}  // namespace vsclab
