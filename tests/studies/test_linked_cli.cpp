// A program linked against vsclab::studies whose main is one call to vsclab::cli_main with its
// own register function (examples/custom_controller: the twisting controller): it has the
// whole command line, and its component is first-class in it.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_support.h"

namespace {

namespace fs = std::filesystem;

using vsclab_test::CliResult;

CliResult linked(const std::string& args) { return vsclab_test::program_result(LINKED_CLI, args); }

TEST(LinkedCli, DescribeListsItsParametersAndTheSlotKeys) {
  const CliResult r = linked("describe twisting");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("twisting (controller, linked)"), std::string::npos) << r.out;
  for (const char* key :
       {"r1", "r2", "gain on sgn(sigma)", "slot keys (any controller):", "sample_period_s"})
    EXPECT_NE(r.out.find(key), std::string::npos) << key << "\n" << r.out;
  // The built-in components are there too.
  EXPECT_NE(linked("describe vsc2").out.find("beta"), std::string::npos);
}

TEST(LinkedCli, ListShowsItBesideTheBuiltIns) {
  const CliResult r = linked("list controllers");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("twisting"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("[linked]"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("vsc2"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("pantograph"), std::string::npos) << r.out;  // controllers only
}

class LinkedRun : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = vsclab_test::scratch("linked",
                                ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::ofstream(dir_ / "s.toml")
        << "[study]\nname = \"s\"\n\n[[run]]\nname = \"tw\"\nt_end_s = 0.5\nstep_s = 1e-4\n"
           "reference = 100.0\nplant = { type = \"pantograph\" }\n"
           "filters = [{ type = \"integrator\" }]\nsaturation = { upper = 0.0 }\n"
           "controller = { type = \"twisting\", r1 = 1000.0, r2 = 500.0 }\n";
  }
  void TearDown() override { fs::remove_all(dir_); }
  CliResult run(const std::string& more) {
    return linked("run " + (dir_ / "s.toml").string() + " --out " + (dir_ / "out").string() +
                  " --no-plots --quiet -j 1 " + more);
  }
  fs::path dir_;
};

TEST_F(LinkedRun, SetOverrideTakesEffect) {
  const CliResult r = run("--set tw.controller.r1=1200 --set tw.controller.sample_period_s=2e-4");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(std::ifstream(dir_ / "out" / "summary.json"));
  ASSERT_EQ(j["runs"].size(), 1u);
  const auto& controller = j["runs"][0]["components"]["controller"];
  EXPECT_EQ(controller["type"], "twisting");
  EXPECT_EQ(controller["params"]["r1"], 1200.0);  // the file says 1000
  EXPECT_EQ(controller["params"]["r2"], 500.0);
  EXPECT_EQ(j["runs"][0]["components"]["controller_sample_period_s"], 2e-4);
  EXPECT_EQ(j["runs"][0]["status"], "ok");
}

TEST_F(LinkedRun, BadOverrideOfItsParameterIsRefused) {
  const CliResult r = run("--set tw.controller.r1=-3");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("--set tw.controller.r1=-3"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("r1 = -3 must be > 0"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

}  // namespace
