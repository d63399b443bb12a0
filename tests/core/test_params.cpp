// Parameter descriptions: ranges, coercion, schema loading and the wording of errors.
// Suites are named core* so that `ctest -R core` selects them.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "../test_constants.h"
#include "vsclab/core/error.h"
#include "vsclab/core/filters/first_order_lag.h"
#include "vsclab/core/params.h"

namespace vsclab {
namespace {

using vsclab_test::kInf;
using vsclab_test::kNaN;

/// what() of the ConfigError thrown by f, or a failure if nothing (or something else) is thrown.
template <class F>
std::string config_error_message(F&& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected a ConfigError, got another exception: " << e.what();
    return {};
  }
  ADD_FAILURE() << "expected a ConfigError, nothing was thrown";
  return {};
}

// A parameter struct with one field of every type, for schema tests.
struct DemoParams {
  double tau_s = 0.5;
  std::int64_t count = 3;
  bool enabled = false;
  std::string method = "rk4";
  std::vector<double> poles{1.0, 2.0};
  std::vector<double> six{0, 0, 0, 0, 0, 0};
  static const ParamSchema<DemoParams>& schema() {
    static const auto s =
        ParamSchema<DemoParams>("demo")
            .real("tau_s", &DemoParams::tau_s, "s", Range::positive(), "a time constant")
            .integer("count", &DemoParams::count, "-", Range::at_least(1), "a count")
            .flag("enabled", &DemoParams::enabled, "a flag")
            .choice("method", &DemoParams::method, {"euler", "midpoint", "rk4"}, "a method")
            .reals("poles", &DemoParams::poles, "rad/s", Range::non_negative(), 2, 3,
                   "two or three poles")
            .reals("six", &DemoParams::six, "m", Range::any(), 6, 6, "exactly six values");
    return s;
  }
};

const ParamSpec& spec(const std::string& name) {
  for (const auto& s : DemoParams::schema().specs())
    if (s.name == name) return s;
  throw std::logic_error("no spec " + name);
}

// ---------------------------------------------------------------------------------------------
// Range

TEST(coreRange, PositiveIsOpenAtZero) {
  const Range r = Range::positive();
  EXPECT_FALSE(r.contains(0.0));
  EXPECT_FALSE(r.contains(-0.0));
  EXPECT_TRUE(r.contains(std::numeric_limits<double>::denorm_min()));
  EXPECT_TRUE(r.contains(1e300));
  EXPECT_FALSE(r.contains(-1.0));
  EXPECT_EQ(r.describe(), "> 0");
}

TEST(coreRange, NonNegativeIsClosedAtZero) {
  const Range r = Range::non_negative();
  EXPECT_TRUE(r.contains(0.0));
  EXPECT_FALSE(r.contains(-std::numeric_limits<double>::denorm_min()));
  EXPECT_EQ(r.describe(), ">= 0");
}

TEST(coreRange, ClosedAndOpenIntervals) {
  const Range c = Range::closed(0.0, 1.0);
  EXPECT_TRUE(c.contains(0.0));
  EXPECT_TRUE(c.contains(1.0));
  EXPECT_FALSE(c.contains(std::nextafter(1.0, 2.0)));
  EXPECT_FALSE(c.contains(std::nextafter(0.0, -1.0)));
  EXPECT_EQ(c.describe(), "in [0, 1]");

  const Range o = Range::open(0.5, 1.0);
  EXPECT_FALSE(o.contains(0.5));
  EXPECT_FALSE(o.contains(1.0));
  EXPECT_TRUE(o.contains(std::nextafter(0.5, 1.0)));
  EXPECT_TRUE(o.contains(std::nextafter(1.0, 0.0)));
  EXPECT_TRUE(o.contains(0.75));
  EXPECT_EQ(o.describe(), "in (0.5, 1)");

  const Range upper_only{-kInf, 5.0, false, true};
  EXPECT_TRUE(upper_only.contains(-1e300));
  EXPECT_FALSE(upper_only.contains(5.0));
  EXPECT_EQ(upper_only.describe(), "< 5");
  EXPECT_EQ(Range::at_least(1.0).describe(), ">= 1");
}

TEST(coreRange, NaNIsAlwaysRefused) {
  for (const Range& r : {Range::any(), Range::any().with_infinite(), Range::positive(),
                         Range::closed(-1, 1), Range::open(0, 1).with_infinite()}) {
    SCOPED_TRACE(r.describe());
    EXPECT_FALSE(r.contains(kNaN));
  }
}

TEST(coreRange, InfinityRefusedUnlessAllowed) {
  const Range any = Range::any();
  EXPECT_FALSE(any.contains(kInf));
  EXPECT_FALSE(any.contains(-kInf));
  EXPECT_TRUE(any.contains(std::numeric_limits<double>::max()));
  EXPECT_EQ(any.describe(), "finite");
  // at_least(0) has hi = +inf, but +inf is still not a finite value.
  EXPECT_FALSE(Range::at_least(0.0).contains(kInf));

  const Range inf_ok = Range::any().with_infinite();
  EXPECT_TRUE(inf_ok.contains(kInf));
  EXPECT_TRUE(inf_ok.contains(-kInf));
  EXPECT_NE(inf_ok.describe().find("inf"), std::string::npos) << inf_ok.describe();
  // Allowing infinities does not widen a finite bound.
  const Range bounded = Range::closed(0.0, 1.0).with_infinite();
  EXPECT_FALSE(bounded.contains(kInf));
  EXPECT_FALSE(bounded.contains(-kInf));
  EXPECT_TRUE(Range::non_negative().with_infinite().contains(kInf));
}

// ---------------------------------------------------------------------------------------------
// ParamSpec::coerce

TEST(coreParamSpec, IntegerIsAcceptedForReal) {
  const ParamValue v = spec("tau_s").coerce(std::int64_t{3}, "demo");
  ASSERT_TRUE(std::holds_alternative<double>(v));
  EXPECT_EQ(std::get<double>(v), 3.0);
}

TEST(coreParamSpec, WrongTypeIsRefused) {
  const std::string m1 =
      config_error_message([] { spec("tau_s").coerce(std::string("0.1"), "demo"); });
  EXPECT_NE(m1.find("wrong type"), std::string::npos) << m1;
  EXPECT_NE(m1.find("tau_s"), std::string::npos) << m1;
  EXPECT_THROW(spec("tau_s").coerce(true, "demo"), ParamError);
  EXPECT_THROW(spec("enabled").coerce(std::int64_t{1}, "demo"), ParamError);
  EXPECT_THROW(spec("method").coerce(1.0, "demo"), ParamError);
  EXPECT_THROW(spec("poles").coerce(std::string("1,2"), "demo"), ParamError);
}

TEST(coreParamSpec, RealRangeIsChecked) {
  EXPECT_EQ(std::get<double>(spec("tau_s").coerce(0.25, "demo")), 0.25);
  EXPECT_THROW(spec("tau_s").coerce(0.0, "demo"), ParamError);
  EXPECT_THROW(spec("tau_s").coerce(kNaN, "demo"), ParamError);
  EXPECT_THROW(spec("tau_s").coerce(kInf, "demo"), ParamError);
}

TEST(coreParamSpec, IntegerAcceptsIntegralRealsOnly) {
  const ParamValue v = spec("count").coerce(2.0, "demo");
  ASSERT_TRUE(std::holds_alternative<std::int64_t>(v));
  EXPECT_EQ(std::get<std::int64_t>(v), 2);
  EXPECT_THROW(spec("count").coerce(2.5, "demo"), ParamError);
  EXPECT_THROW(spec("count").coerce(kNaN, "demo"), ParamError);
  const std::string m = config_error_message([] { spec("count").coerce(std::int64_t{0}, "demo"); });
  EXPECT_NE(m.find(">= 1"), std::string::npos) << m;
}

TEST(coreParamSpec, ChoiceTypoSuggestsTheNearestOption) {
  EXPECT_EQ(std::get<std::string>(spec("method").coerce(std::string("midpoint"), "demo")),
            "midpoint");
  const std::string m =
      config_error_message([] { spec("method").coerce(std::string("rk5"), "demo"); });
  EXPECT_NE(m.find("did you mean \"rk4\""), std::string::npos) << m;
  EXPECT_NE(m.find("must be one of: euler, midpoint, rk4"), std::string::npos) << m;
  // Nothing close: the options are listed, nothing is suggested.
  const std::string far =
      config_error_message([] { spec("method").coerce(std::string("xyzzy_plugh"), "demo"); });
  EXPECT_EQ(far.find("did you mean"), std::string::npos) << far;
  EXPECT_NE(far.find("euler, midpoint, rk4"), std::string::npos) << far;
}

TEST(coreParamSpec, RealListSizeRules) {
  const ParamSpec& poles = spec("poles");
  EXPECT_NO_THROW(poles.coerce(std::vector<double>{1, 2}, "demo"));
  EXPECT_NO_THROW(poles.coerce(std::vector<double>{1, 2, 3}, "demo"));
  EXPECT_THROW(poles.coerce(std::vector<double>{1}, "demo"), ParamError);
  EXPECT_THROW(poles.coerce(std::vector<double>{1, 2, 3, 4}, "demo"), ParamError);
  EXPECT_THROW(poles.coerce(std::vector<double>{}, "demo"), ParamError);
  // A scalar is a list of one, which is too short here.
  EXPECT_THROW(poles.coerce(1.0, "demo"), ParamError);
  // Each element obeys the range.
  EXPECT_THROW(poles.coerce(std::vector<double>{1, -2}, "demo"), ParamError);
  EXPECT_THROW(poles.coerce(std::vector<double>{1, kNaN}, "demo"), ParamError);
  EXPECT_EQ(poles.rule(), "must be a list of 2 to 3 numbers, each >= 0 (rad/s)");

  const ParamSpec& six = spec("six");
  EXPECT_THROW(six.coerce(std::vector<double>(5, 0.0), "demo"), ParamError);
  EXPECT_NO_THROW(six.coerce(std::vector<double>(6, 0.0), "demo"));
  EXPECT_NE(six.rule().find("exactly 6"), std::string::npos) << six.rule();
}

TEST(coreParamSpec, ListFromScalarAndIntegerIsWidened) {
  ParamSpec one = spec("poles");
  one.min_size = 1;
  const ParamValue v = one.coerce(std::int64_t{4}, "demo");
  ASSERT_TRUE(std::holds_alternative<std::vector<double>>(v));
  EXPECT_EQ(std::get<std::vector<double>>(v), std::vector<double>{4.0});
}

TEST(coreParamSpec, RuleWording) {
  EXPECT_EQ(spec("tau_s").rule(), "must be > 0 (s)");
  EXPECT_EQ(spec("count").rule(), "must be an integer >= 1");
  EXPECT_EQ(spec("enabled").rule(), "must be true or false");
  EXPECT_EQ(spec("six").rule().rfind("must be a list of exactly 6 numbers", 0), 0u)
      << spec("six").rule();
}

// ---------------------------------------------------------------------------------------------
// ParamSchema

TEST(coreParamSchema, FromMapOverridesOnlyTheGivenKeys) {
  const DemoParams p =
      DemoParams::schema().from_map({{"tau_s", std::int64_t{2}}, {"method", std::string("euler")}});
  EXPECT_EQ(p.tau_s, 2.0);
  EXPECT_EQ(p.method, "euler");
  EXPECT_EQ(p.count, 3);  // default
  EXPECT_EQ(p.poles, (std::vector<double>{1.0, 2.0}));
}

TEST(coreParamSchema, SpecsCarryTheDefaults) {
  const auto& specs = DemoParams::schema().specs();
  ASSERT_EQ(specs.size(), 6u);
  EXPECT_EQ(std::get<double>(specs[0].default_value), 0.5);
  EXPECT_EQ(std::get<std::int64_t>(specs[1].default_value), 3);
  EXPECT_EQ(std::get<std::string>(specs[3].default_value), "rk4");
  // to_map of the defaults reads back through from_map to the same struct.
  const DemoParams d{};
  const DemoParams back = DemoParams::schema().from_map(DemoParams::schema().to_map(d));
  EXPECT_EQ(back.tau_s, d.tau_s);
  EXPECT_EQ(back.method, d.method);
  EXPECT_EQ(back.six, d.six);
}

TEST(coreParamSchema, UnknownKeyNamesTheNearestKey) {
  const std::string m = config_error_message([] {
    FirstOrderLagParams::schema().from_map({{"tua_s", 0.1}});
  });
  EXPECT_NE(m.find("first_order_lag"), std::string::npos) << m;
  EXPECT_NE(m.find("\"tua_s\""), std::string::npos) << m;
  EXPECT_NE(m.find("did you mean \"tau_s\""), std::string::npos) << m;
  // The known keys are listed too.
  EXPECT_NE(m.find("initial_output"), std::string::npos) << m;
}

TEST(coreParamSchema, UnknownKeyWithoutNearMatchListsTheKnownKeys) {
  const std::string m = config_error_message([] {
    FirstOrderLagParams::schema().from_map({{"nonsense_key_xyz", 1.0}});
  });
  EXPECT_EQ(m.find("did you mean"), std::string::npos) << m;
  EXPECT_NE(m.find("tau_s, gain, initial_output"), std::string::npos) << m;
}

TEST(coreParamSchema, ValidateChecksAStructBuiltInCpp) {
  DemoParams p;
  EXPECT_NO_THROW(DemoParams::schema().validate(p));
  p.poles = {1.0};
  EXPECT_THROW(DemoParams::schema().validate(p), ParamError);
}

// ---------------------------------------------------------------------------------------------
// ParamError

TEST(coreParamError, MessageNamesComponentKeyValueAndRule) {
  try {
    FirstOrderLag lag({.tau_s = -1});
    FAIL() << "FirstOrderLag accepted tau_s = -1";
  } catch (const ParamError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("first_order_lag"), std::string::npos) << m;
    EXPECT_NE(m.find("tau_s"), std::string::npos) << m;
    EXPECT_NE(m.find("-1"), std::string::npos) << m;
    EXPECT_NE(m.find("> 0"), std::string::npos) << m;
    EXPECT_EQ(e.component(), "first_order_lag");
    EXPECT_EQ(e.key(), "tau_s");
    EXPECT_EQ(e.value(), "-1");
    EXPECT_EQ(e.rule(), "must be > 0 (s)");
  }
}

TEST(coreParamError, IsAConfigError) {
  EXPECT_THROW(FirstOrderLag({.tau_s = 0.0}), ConfigError);
  EXPECT_THROW(FirstOrderLag({.tau_s = kNaN}), ParamError);
  EXPECT_THROW(FirstOrderLag({.tau_s = 0.1, .gain = kInf}), ParamError);
  EXPECT_NO_THROW(FirstOrderLag({.tau_s = 1e-9}));
}

TEST(coreParamError, ValueIsPrintedReadably) {
  EXPECT_EQ(to_string(ParamValue(0.1)), "0.1");
  EXPECT_EQ(to_string(ParamValue(kNaN)), "nan");
  EXPECT_EQ(to_string(ParamValue(-kInf)), "-inf");
  EXPECT_EQ(to_string(ParamValue(std::int64_t{-7})), "-7");
  EXPECT_EQ(to_string(ParamValue(std::string("rk4"))), "\"rk4\"");
  EXPECT_EQ(to_string(ParamValue(std::vector<double>{1, 2.5})), "[1, 2.5]");
}

// ---------------------------------------------------------------------------------------------
// nearest_name

TEST(coreNearestName, FindsCloseNamesOnly) {
  const std::vector<std::string> keys{"tau_s", "gain", "initial_output"};
  EXPECT_EQ(nearest_name("tua_s", keys), "tau_s");
  EXPECT_EQ(nearest_name("TAU_S", keys), "tau_s");  // case-insensitive
  EXPECT_EQ(nearest_name("gian", keys), "gain");
  EXPECT_EQ(nearest_name("initial_outptu", keys), "initial_output");
  EXPECT_EQ(nearest_name("zzzzzzzz", keys), "");
  EXPECT_EQ(nearest_name("tau_s", {}), "");
}

}  // namespace
}  // namespace vsclab
