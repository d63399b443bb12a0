// The implicit laws in ensembles (tests/studies/data/ensemble_implicit.toml): Test 1's chain
// with smc1_implicit and with super_twisting_implicit, 8 cases of each with gains of their own,
// sample on the lanes (Ensemble::samples_on_lanes: the measurement, σ and the laws' lane sample)
// and give every case the bits of its scalar run, for AVX2 and AVX-512 where the CPU has them.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "ensemble_check.h"
#include "vsclab/core/ensemble.h"
#include "vsclab/studies/builtin.h"
#include "vsclab/studies/study.h"

namespace vsclab {
namespace {

namespace fs = std::filesystem;

TEST(Ensemble, ImplicitLawsSampleOnTheLanesAndGiveTheirScalarBits) {
  if (test::archs().empty()) GTEST_SKIP() << "no lane path on this CPU or build";
  const PreparedStudy ps = load_study(
      fs::path(VSCLAB_SOURCE_DIR) / "tests" / "studies" / "data" / "ensemble_implicit.toml",
      builtin_catalog());
  for (const std::string law : {"smc1_implicit", "super_twisting_implicit"}) {
    std::vector<std::size_t> g;
    for (std::size_t i = 0; i < ps.study.runs.size(); ++i)
      if (ps.study.runs[i].sweep == law) {
        g.push_back(i);
        EXPECT_EQ(ps.simulators[i].loop().controller->type_name(), law);
      }
    ASSERT_EQ(g.size(), 8u) << law;
    for (const LaneArch arch : test::archs())
      EXPECT_EQ(test::check_on_lanes(ps, g, arch, law), 8 / lane_width(arch))
          << law << " " << to_string(arch);
  }
}

}  // namespace
}  // namespace vsclab
