// Saturation between the actuator and the plant.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "../test_constants.h"
#include "vsclab/core/error.h"
#include "vsclab/core/saturation.h"

namespace vsclab {
namespace {

using vsclab_test::kInf;

TEST(coreSaturation, ClampsEveryChannel) {
  const Saturation s({.lower = -1.0, .upper = 2.0});
  const std::vector<double> in{-5.0, -1.0, 0.5, 2.0, 3.0};
  std::vector<double> out(in.size());
  s.apply(in, out);
  EXPECT_EQ(out, (std::vector<double>{-1.0, -1.0, 0.5, 2.0, 2.0}));
}

TEST(coreSaturation, ActiveOnlyStrictlyOutsideTheBounds) {
  const Saturation s({.lower = -1.0, .upper = 2.0});
  EXPECT_TRUE(s.active(std::nextafter(-1.0, -2.0)));
  EXPECT_FALSE(s.active(-1.0));
  EXPECT_FALSE(s.active(0.0));
  EXPECT_FALSE(s.active(2.0));
  EXPECT_TRUE(s.active(std::nextafter(2.0, 3.0)));
  EXPECT_TRUE(s.active(kInf));
}

TEST(coreSaturation, DefaultIsUnbounded) {
  const Saturation s;
  EXPECT_EQ(s.lower(), -kInf);
  EXPECT_EQ(s.upper(), kInf);
  const std::vector<double> in{-1e300, 0.0, 1e300};
  std::vector<double> out(3);
  s.apply(in, out);
  EXPECT_EQ(out, in);
  EXPECT_FALSE(s.active(1e300));
  EXPECT_FALSE(s.active(-1e300));
}

TEST(coreSaturation, OneSidedPantographBound) {
  // The wire can only pull: upper = 0.
  const Saturation s({.lower = -kInf, .upper = 0.0});
  std::vector<double> out(2);
  s.apply(std::vector<double>{-40.0, 15.0}, out);
  EXPECT_EQ(out[0], -40.0);
  EXPECT_EQ(out[1], 0.0);
  EXPECT_TRUE(s.active(15.0));
  EXPECT_FALSE(s.active(-1e9));
}

TEST(coreSaturation, EqualBoundsPinTheValue) {
  const Saturation s({.lower = 0.5, .upper = 0.5});
  std::vector<double> out(1);
  s.apply(std::vector<double>{-3.0}, out);
  EXPECT_EQ(out[0], 0.5);
}

TEST(coreSaturation, LowerAboveUpperIsRefused) {
  try {
    Saturation s({.lower = 1.0, .upper = -1.0});
    FAIL() << "lower > upper accepted";
  } catch (const ParamError& e) {
    EXPECT_EQ(e.component(), "saturation");
    EXPECT_EQ(e.key(), "lower");
    EXPECT_NE(std::string(e.what()).find("upper"), std::string::npos) << e.what();
  }
  EXPECT_THROW(Saturation({.lower = std::nan(""), .upper = 1.0}), ParamError);
}

}  // namespace
}  // namespace vsclab
