// The parameter rules of every built-in component against a table written out by hand
// (tests/core/data/param_rules.txt): the same parameters in the same order, the same types, and
// for each rule both sides of every bound probed through ParamSpec::coerce, the function every
// factory validates with. The generated bad-value cases of test_conformance.cpp then show that
// the factories refuse what the schema refuses; this file shows that the schema refuses what the
// physics does, so a wrong range (> 0 for >= 0, a missing upper bound, a choice too many) fails
// here instead of passing there.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "../test_constants.h"
#include "vsclab/core/catalog.h"
#include "vsclab/core/error.h"
#include "vsclab/studies/builtin.h"

namespace vsclab {
namespace {

using vsclab_test::kInf;

/// An interval as the table writes it: "(0, inf)", "[0.5, 1)", "[-inf, inf]".
struct Interval {
  double lo = -kInf, hi = kInf;
  bool lo_closed = false, hi_closed = false;
  bool contains(double v) const {
    return (lo_closed ? v >= lo : v > lo) && (hi_closed ? v <= hi : v < hi);
  }
  /// A value well inside.
  double inside() const {
    if (std::isfinite(lo) && std::isfinite(hi)) return 0.5 * (lo + hi);
    if (std::isfinite(lo)) return lo + 1.0;
    if (std::isfinite(hi)) return hi - 1.0;
    return 0.0;
  }
};

struct Rule {
  std::string param, type;  ///< type: real, integer, list, choice, bool, path
  Interval range;
  std::size_t min_size = 0, max_size = std::numeric_limits<std::size_t>::max();
  std::vector<std::string> choices;
  int line = 0;
};

double parse_bound(std::string s) {
  if (s == "inf") return kInf;
  if (s == "-inf") return -kInf;
  return std::stod(s);
}

/// "(a, b)" from the words "(a," and "b)".
Interval parse_interval(const std::string& a, const std::string& b) {
  Interval r;
  r.lo_closed = a.front() == '[';
  r.hi_closed = b.back() == ']';
  r.lo = parse_bound(a.substr(1, a.size() - 2));
  r.hi = parse_bound(b.substr(0, b.size() - 1));
  return r;
}

/// "kind/component" → its rules, in the file's order.
using RuleTable = std::map<std::string, std::vector<Rule>>;

RuleTable read_table() {
  const std::string path = std::string(VSCLAB_SOURCE_DIR) + "/tests/core/data/param_rules.txt";
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  RuleTable table;
  std::string text;
  for (int n = 1; std::getline(in, text); ++n) {
    text = text.substr(0, text.find('#'));
    std::istringstream words(text);
    std::string component;
    Rule r;
    r.line = n;
    if (!(words >> component >> r.param >> r.type)) continue;
    std::vector<std::string> rest;
    for (std::string w; words >> w;) rest.push_back(w);
    if (r.type == "real" || r.type == "integer") {
      r.range = parse_interval(rest.at(0), rest.at(1));
    } else if (r.type == "list") {
      const std::string& sizes = rest.at(0);
      const auto dots = sizes.find("..");
      r.min_size = std::stoul(sizes.substr(0, dots));
      const std::string max = sizes.substr(dots + 2);
      if (max != "*") r.max_size = std::stoul(max);
      r.range = parse_interval(rest.at(1), rest.at(2));
    } else if (r.type == "choice") {
      r.choices = rest;
    } else if (r.type != "bool" && r.type != "path") {
      throw std::runtime_error(path + ":" + std::to_string(n) + ": unknown type " + r.type);
    }
    table[component].push_back(std::move(r));
  }
  return table;
}

const RuleTable& table() {
  static const RuleTable t = read_table();
  return t;
}

/// Every built-in component with parameters from values ("sum" is built from other sources).
std::map<std::string, const std::vector<ParamSpec>*> builtin_specs() {
  static const Catalog cat = make_builtin_catalog();
  std::map<std::string, const std::vector<ParamSpec>*> out;
  auto add = [&out](const auto& registry) {
    for (const auto& kv : registry.entries()) {  // no structured binding: Clang 14 refuses
      const auto& entry = kv.second;             // one inside the requires-expression
      if constexpr (requires { entry.composite; })
        if (entry.composite) continue;
      out[registry.kind() + "/" + kv.first] = &entry.params;
    }
  };
  add(cat.plants), add(cat.actuators), add(cat.filters), add(cat.controllers);
  add(cat.sources), add(cat.surfaces);
  return out;
}

std::string type_word(ParamType t) {
  switch (t) {
    case ParamType::Real:
      return "real";
    case ParamType::Integer:
      return "integer";
    case ParamType::RealList:
      return "list";
    case ParamType::Choice:
      return "choice";
    case ParamType::Bool:
      return "bool";
    case ParamType::Path:
      return "path";
  }
  return "?";
}

bool accepts(const ParamSpec& s, const ParamValue& v) {
  try {
    s.coerce(v, "probe");
    return true;
  } catch (const ConfigError&) {
    return false;
  }
}

/// The values just outside and just inside each end of `r` (nextafter steps for reals, ±1 for
/// integers), each with whether the table's rule accepts it.
std::vector<std::pair<double, bool>> bound_probes(const Interval& r, bool integer) {
  std::vector<std::pair<double, bool>> out;
  auto step = [integer](double v, double dir) {
    return integer ? v + dir : std::nextafter(v, dir * kInf);
  };
  for (const auto& [end, closed, dir] :
       {std::tuple{r.lo, r.lo_closed, -1.0}, std::tuple{r.hi, r.hi_closed, 1.0}}) {
    if (std::isinf(end)) {
      if (!integer) out.emplace_back(end, closed);  // the infinity itself
      continue;
    }
    out.emplace_back(end, closed);
    out.emplace_back(step(end, dir), false);  // one step outside
    out.emplace_back(step(end, -dir), true);  // one step inside
  }
  out.emplace_back(std::numeric_limits<double>::quiet_NaN(), false);
  if (integer) out.emplace_back(std::floor(r.inside()) + 0.5, false);  // not an integer
  return out;
}

void check_rule(const std::string& component, const ParamSpec& s, const Rule& r) {
  SCOPED_TRACE(component + "." + s.name + " (param_rules.txt:" + std::to_string(r.line) +
               "; the schema says: " + s.rule() + ")");
  ASSERT_EQ(type_word(s.type), r.type);
  if (r.type == "real" || r.type == "integer") {
    for (const auto& [v, ok] : bound_probes(r.range, r.type == "integer")) {
      const ParamValue value = r.type == "integer" && std::isfinite(v) && v == std::floor(v)
                                   ? ParamValue(static_cast<std::int64_t>(v))
                                   : ParamValue(v);
      EXPECT_EQ(accepts(s, value), ok) << "value " << v;
    }
  } else if (r.type == "list") {
    const double fill = r.range.inside();
    const std::size_t n = std::max<std::size_t>(r.min_size, 1);
    if (r.min_size > 0) {
      EXPECT_FALSE(accepts(s, std::vector<double>(r.min_size - 1, fill)));
    }
    EXPECT_TRUE(accepts(s, std::vector<double>(r.min_size, fill))) << "size " << r.min_size;
    if (r.max_size != std::numeric_limits<std::size_t>::max()) {
      EXPECT_TRUE(accepts(s, std::vector<double>(r.max_size, fill))) << "size " << r.max_size;
      EXPECT_FALSE(accepts(s, std::vector<double>(r.max_size + 1, fill)));
    } else {
      EXPECT_TRUE(accepts(s, std::vector<double>(n + 40, fill))) << "no maximum size";
    }
    if (n > r.max_size) return;
    for (const auto& [v, ok] : bound_probes(r.range, false)) {
      std::vector<double> list(n, fill);
      list.back() = v;
      EXPECT_EQ(accepts(s, list), ok) << "element " << v;
    }
  } else if (r.type == "choice") {
    EXPECT_EQ(s.choices, r.choices);
    for (const std::string& c : r.choices) EXPECT_TRUE(accepts(s, c)) << c;
    EXPECT_FALSE(accepts(s, std::string("not_") + r.choices.front()));
  }
}

class ParamRuleTable : public ::testing::TestWithParam<std::string> {};

TEST_P(ParamRuleTable, SchemaHasTheHandWrittenRules) {
  const std::string& component = GetParam();
  const auto specs = builtin_specs();
  const std::vector<ParamSpec>& schema = *specs.at(component);
  const auto it = table().find(component);
  ASSERT_NE(it, table().end()) << component << " has no rows in tests/core/data/param_rules.txt";
  const std::vector<Rule>& rules = it->second;
  std::vector<std::string> schema_names, table_names;
  for (const ParamSpec& s : schema) schema_names.push_back(s.name);
  for (const Rule& r : rules) table_names.push_back(r.param);
  ASSERT_EQ(schema_names, table_names) << component << ": the parameters differ";
  for (std::size_t i = 0; i < schema.size(); ++i) check_rule(component, schema[i], rules[i]);
}

std::vector<std::string> component_names() {
  std::vector<std::string> out;
  for (const auto& [name, specs] : builtin_specs()) out.push_back(name);
  return out;
}

INSTANTIATE_TEST_SUITE_P(ParamRules, ParamRuleTable, ::testing::ValuesIn(component_names()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string s = info.param;
                           for (char& c : s)
                             if (c == '/') c = '_';
                           return s;
                         });

TEST(ParamRules, TableNamesOnlyBuiltinComponents) {
  const auto specs = builtin_specs();
  for (const auto& [component, rules] : table())
    EXPECT_TRUE(specs.contains(component)) << "param_rules.txt: no built-in " << component;
  EXPECT_EQ(table().size(), specs.size());
}

TEST(ParamRules, ProbesTellAWrongBoundApart) {
  // The probes are sharp: a rule "> 0" checked against the table's "[0, inf)" fails at 0, and
  // "(0.5, 1)" against "[0.5, 1]" fails at both ends.
  ParamSpec s;
  s.name = "x";
  s.range = Range::positive();
  const Interval closed{0.0, kInf, true, false};
  int disagree = 0;
  for (const auto& [v, ok] : bound_probes(closed, false)) disagree += accepts(s, v) != ok;
  EXPECT_EQ(disagree, 1);
  s.range = Range::open(0.5, 1.0);
  const Interval both{0.5, 1.0, true, true};
  disagree = 0;
  for (const auto& [v, ok] : bound_probes(both, false)) disagree += accepts(s, v) != ok;
  EXPECT_EQ(disagree, 2);
}

}  // namespace
}  // namespace vsclab
