// Registry: names → factories, error messages for unknown and duplicate names, the built-in
// catalog.

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "vsclab/core/catalog.h"
#include "vsclab/core/error.h"
#include "vsclab/core/filters/first_order_lag.h"
#include "vsclab/core/filters/integrator.h"
#include "vsclab/core/registry.h"
#include "vsclab/studies/builtin.h"

namespace vsclab {
namespace {

Registry<Filter> two_filters() {
  Registry<Filter> r("filters");
  add_component<FirstOrderLag>(r, "first_order_lag", "lag");
  add_component<Integrator>(r, "integrator", "integrator");
  return r;
}

/// An entry that builds an Integrator under another name: Registry::add takes any name (the
/// checked way, add_component, requires the class's own).
Registry<Filter>::Entry integrator_as(const std::string& name) {
  Registry<Filter>::Entry e;
  e.name = name;
  e.params = IntegratorParams::schema().specs();
  e.factory = [](const ParamMap& m) -> std::unique_ptr<const Filter> {
    return std::make_unique<Integrator>(IntegratorParams::schema().from_map(m));
  };
  return e;
}

bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

TEST(coreRegistry, UnknownNameListsTheKnownNames) {
  const auto r = two_filters();
  try {
    r.at("first_order_lagg");
    FAIL() << "unknown name accepted";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_TRUE(contains(m, "unknown filter \"first_order_lagg\"")) << m;
    EXPECT_TRUE(contains(m, "did you mean \"first_order_lag\"")) << m;
    EXPECT_TRUE(contains(m, "known filters: first_order_lag, integrator")) << m;
  }
  EXPECT_THROW(r.create("no_such_filter"), ConfigError);
  EXPECT_FALSE(r.contains("no_such_filter"));
  EXPECT_TRUE(r.contains("integrator"));
}

TEST(coreRegistry, DuplicateNameIsRefused) {
  auto r = two_filters();
  try {
    add_component<FirstOrderLag>(r, "another one");
    FAIL() << "duplicate name accepted";
  } catch (const ConfigError& e) {
    EXPECT_TRUE(contains(e.what(), "\"first_order_lag\"")) << e.what();
    EXPECT_TRUE(contains(e.what(), "already registered")) << e.what();
  }
  // The first registration is kept.
  EXPECT_NE(dynamic_cast<const FirstOrderLag*>(r.create("first_order_lag").get()), nullptr);
  EXPECT_EQ(r.names().size(), 2u);
}

TEST(coreRegistry, DuplicateMessageNamesBothOrigins) {
  auto r = two_filters();
  Registry<Filter>::Entry e;
  e.name = "integrator";
  e.origin = "plugin_x.so";
  e.factory = [](const ParamMap&) { return std::make_unique<Integrator>(); };
  try {
    r.add(std::move(e));
    FAIL() << "duplicate name accepted";
  } catch (const ConfigError& err) {
    EXPECT_TRUE(contains(err.what(), "plugin_x.so")) << err.what();
    EXPECT_TRUE(contains(err.what(), "built-in")) << err.what();
  }
}

TEST(coreRegistry, CreatePassesTheParameters) {
  const auto r = two_filters();
  const auto f = r.create("first_order_lag", {{"tau_s", 0.5}, {"gain", std::int64_t{3}}});
  const auto* lag = dynamic_cast<const FirstOrderLag*>(f.get());
  ASSERT_NE(lag, nullptr);
  EXPECT_EQ(lag->params().tau_s, 0.5);
  EXPECT_EQ(lag->params().gain, 3.0);
  EXPECT_EQ(lag->params().initial_output, 0.0);
  EXPECT_EQ(lag->type_name(), "first_order_lag");
  // Defaults without parameters.
  const auto def_owner = r.create("first_order_lag");
  const auto* def = dynamic_cast<const FirstOrderLag*>(def_owner.get());
  ASSERT_NE(def, nullptr);
  EXPECT_EQ(def->params().tau_s, 0.1);
}

TEST(coreRegistry, CreateRefusesBadParameters) {
  const auto r = two_filters();
  EXPECT_THROW(r.create("first_order_lag", {{"tau_s", -0.5}}), ParamError);
  EXPECT_THROW(r.create("first_order_lag", {{"tau", 0.5}}), ConfigError);
}

TEST(coreRegistry, EntryCarriesTheSchema) {
  const auto r = two_filters();
  const auto& e = r.at("first_order_lag");
  std::vector<std::string> names;
  for (const auto& s : e.params) names.push_back(s.name);
  EXPECT_EQ(names, (std::vector<std::string>{"tau_s", "gain", "initial_output"}));
  EXPECT_EQ(e.description, "lag");
  EXPECT_EQ(e.origin, "built-in");
  EXPECT_EQ(r.kind(), "filters");
}

// A component's name is written once (kName); add_component refuses a class whose base class or
// schema was given another name, and a name that is not the class's own.
struct Misnamed final : Filter {
  struct Params {
    static const ParamSchema<Params>& schema() {
      static const auto s = ParamSchema<Params>("misnamed");
      return s;
    }
  };
  static constexpr const char* kName = "misnamed";
  explicit Misnamed(const Params&) : Filter("misnamd", 0, 1, 1, true) {}  // the typo
  void do_derivatives(double, ConstSpan, ConstSpan, Span) const override {}
  void do_output(double, ConstSpan, ConstSpan u, Span y) const override { y[0] = u[0]; }
};

TEST(coreRegistry, ANameThatIsNotTheClassesOwnIsRefusedAtRegistration) {
  Registry<Filter> r("filters");
  try {
    add_component<Misnamed>(r, "a filter with a typo in its base-class name");
    FAIL() << "a mismatched name was registered";
  } catch (const ConfigError& e) {
    EXPECT_TRUE(contains(e.what(), "\"misnamed\" cannot be registered")) << e.what();
    EXPECT_TRUE(contains(e.what(), "reports the name \"misnamd\"")) << e.what();
  }
  EXPECT_THROW(add_component<Integrator>(r, "my_integrator", "another name"), ConfigError);
  EXPECT_TRUE(r.names().empty());
  add_component<Integrator>(r, "integrator K/s");  // under its kName
  EXPECT_EQ(r.names(), std::vector<std::string>{"integrator"});
}

TEST(coreRegistry, NamesAreSorted) {
  Registry<Filter> r("filters");
  r.add(integrator_as("zeta_filter"));
  r.add(integrator_as("alpha_filter"));
  r.add(integrator_as("mid_filter"));
  EXPECT_EQ(r.names(), (std::vector<std::string>{"alpha_filter", "mid_filter", "zeta_filter"}));
}

TEST(coreRegistry, RegisteringTheCoreTwiceIsRefused) {
  Catalog c;
  register_core(c);
  EXPECT_THROW(register_core(c), ConfigError);
}

TEST(coreCatalog, BuiltinCatalogHasEveryComponent) {
  const Catalog& c = builtin_catalog();
  for (const char* n : {"integrator", "first_order_lag", "transfer_function"})
    EXPECT_TRUE(c.filters.contains(n)) << n;
  for (const char* n : {"ideal_gain", "second_order"}) EXPECT_TRUE(c.actuators.contains(n)) << n;
  for (const char* n : {"mass_spring_damper", "pantograph"}) EXPECT_TRUE(c.plants.contains(n)) << n;
  for (const char* n : {"vsc2", "pi", "passive"}) EXPECT_TRUE(c.controllers.contains(n)) << n;
  // Each component sits in its own registry only.
  EXPECT_FALSE(c.plants.contains("pi"));
  EXPECT_FALSE(c.filters.contains("ideal_gain"));
  EXPECT_EQ(c.plants.kind(), "plants");
  EXPECT_EQ(c.controllers.kind(), "controllers");
}

TEST(coreCatalog, MakeBuiltinCatalogIsFreshAndEqual) {
  Catalog fresh = make_builtin_catalog();
  const Catalog& shared = builtin_catalog();
  EXPECT_EQ(fresh.plants.names(), shared.plants.names());
  EXPECT_EQ(fresh.controllers.names(), shared.controllers.names());
  EXPECT_EQ(fresh.filters.names(), shared.filters.names());
  EXPECT_EQ(fresh.actuators.names(), shared.actuators.names());
  // Adding to the fresh one leaves the shared one alone.
  fresh.filters.add(integrator_as("extra_integrator"));
  EXPECT_TRUE(fresh.filters.contains("extra_integrator"));
  EXPECT_FALSE(shared.filters.contains("extra_integrator"));
}

}  // namespace
}  // namespace vsclab
