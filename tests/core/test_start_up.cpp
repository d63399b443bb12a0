// What a program that links vsclab::studies but neither tunes nor falsifies loads at start-up:
// not pagmo2, the optimizers' library (studies/CMakeLists.txt, the unity batches' two tiers).
// Loading it costs about 50 ms per process (its static initialisation, with TBB and
// Boost.Serialization), which every test process and every program of the library's users
// would pay (docs/development.md, "The unity build").

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "vsclab/studies/builtin.h"

namespace vsclab {
namespace {

TEST(StartUp, AProgramThatDoesNotTuneDoesNotLoadPagmo) {
#if !defined(__linux__)
  GTEST_SKIP() << "reads /proc/self/maps (Linux)";
#elif VSCLAB_SHARED_LIBS
  GTEST_SKIP() << "a shared vsclab_studies loads pagmo2 with itself";
#endif
  // This program uses the library (the catalog, as every test executable does)...
  ASSERT_FALSE(builtin_catalog().plants.names().empty());
  // ...and no code of it that reaches the optimizers.
  std::ifstream maps("/proc/self/maps");
  ASSERT_TRUE(maps) << "cannot read /proc/self/maps";
  std::string line;
  while (std::getline(maps, line))
    EXPECT_EQ(line.find("libpagmo"), std::string::npos) << "pagmo2 is loaded: " << line;
}

}  // namespace
}  // namespace vsclab
