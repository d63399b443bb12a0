// Conformance of the parameters: every component of the built-in catalog must refuse every
// out-of-range, non-finite or ill-typed parameter value with a ConfigError that names the
// parameter (one test per component, parameter and kind of bad value, named after the three).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <exception>
#include <limits>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "../test_constants.h"
#include "conformance_test_support.h"
#include "vsclab/core/error.h"

namespace vsclab {
namespace {

using vsclab_test::kInf;
using vsclab_test::kNaN;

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
    // A component with a lane path: the registry's coefficients of the map are refused with the
    // same message. The schema refuses these values (above), in from_map, which both ways call:
    // this shows that of_params goes through it; the constructors' own checks are
    // test_conformance_coefficients.cpp's.
    const auto of_params = with_registry(
        p.component, [&](const auto& r) { return r.at(p.component.name).coefficients.of_params; });
    if (of_params) {
      try {
        of_params({{p.param, p.bad}});
        ADD_FAILURE() << "coefficients.of_params accepted what the factory refused: " << m;
      } catch (const ConfigError& e) {
        EXPECT_EQ(std::string(e.what()), m);
      }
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
