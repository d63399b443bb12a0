// CsvWriter: atomic rename on end(), clean-up of partial files, lossless values.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "vsclab/core/csv_writer.h"
#include "vsclab/core/sensor.h"

namespace vsclab {
namespace {

namespace fs = std::filesystem;

/// A fresh directory per test, removed afterwards.
class coreCsvWriter : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("vsclab_csv_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  fs::path dir_;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::vector<std::string>> split_lines(const std::string& text) {
  std::vector<std::vector<std::string>> out;
  std::stringstream ss(text);
  std::string line;
  while (std::getline(ss, line)) {
    std::vector<std::string> cells;
    std::stringstream ls(line);
    std::string cell;
    while (std::getline(ls, cell, ',')) cells.push_back(cell);
    out.push_back(cells);
  }
  return out;
}

TEST_F(coreCsvWriter, FileAppearsOnlyAfterEnd) {
  const fs::path p = dir_ / "signals.csv";
  const fs::path part = dir_ / "signals.csv.part";
  CsvWriter w(p);
  EXPECT_EQ(w.path(), p);
  w.begin({"t", "y"});
  w.row(std::vector<double>{0.0, 1.0});
  w.row(std::vector<double>{0.5, 2.0});
  EXPECT_FALSE(fs::exists(p));
  EXPECT_TRUE(fs::exists(part));
  EXPECT_EQ(w.rows(), 2u);
  w.end();
  EXPECT_TRUE(fs::exists(p));
  EXPECT_FALSE(fs::exists(part));
  EXPECT_EQ(slurp(p), "t,y\n0,1\n0.5,2\n");
  EXPECT_NO_THROW(w.end());  // a second end() is harmless
  EXPECT_TRUE(fs::exists(p));
}

TEST_F(coreCsvWriter, DestroyingWithoutEndRemovesThePartialFile) {
  const fs::path p = dir_ / "aborted.csv";
  {
    CsvWriter w(p);
    w.begin({"a"});
    for (int i = 0; i < 20000; ++i)
      w.row(std::vector<double>{static_cast<double>(i)});  // past one buffer flush
    ASSERT_TRUE(fs::exists(dir_ / "aborted.csv.part"));
  }
  EXPECT_FALSE(fs::exists(p));
  EXPECT_FALSE(fs::exists(dir_ / "aborted.csv.part"));
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(coreCsvWriter, ValuesRoundTripExactly) {
  std::vector<double> values{0.1,
                             1.0 / 3.0,
                             -2.0 / 3.0,
                             std::nextafter(1.0, 2.0),
                             std::nextafter(1.0, 0.0),
                             123456789.123456789,
                             1e-300,
                             -2.5e-310,  // subnormal
                             std::numeric_limits<double>::denorm_min(),
                             DBL_MIN,
                             DBL_MAX,
                             -DBL_MAX,
                             6.02214076e23,
                             0.0,
                             std::numeric_limits<double>::infinity(),
                             -std::numeric_limits<double>::infinity()};
  // Random doubles over a wide range of exponents.
  for (std::uint64_t i = 0; i < 2000; ++i) {
    const double m = 2.0 * counter_uniform(9, 0, i) - 1.0;
    const int e = static_cast<int>(counter_uniform(9, 1, i) * 600.0) - 300;
    values.push_back(std::ldexp(m, e));
  }
  const fs::path p = dir_ / "values.csv";
  {
    CsvWriter w(p);
    std::vector<std::string> cols;
    for (std::size_t i = 0; i < values.size(); ++i)
      cols.push_back(std::string("c").append(std::to_string(i)));
    w.begin(cols);
    w.row(values);
    w.row(values);
    w.end();
  }
  const auto lines = split_lines(slurp(p));
  ASSERT_EQ(lines.size(), 3u);
  ASSERT_EQ(lines[0].size(), values.size());
  EXPECT_EQ(lines[0][0], "c0");
  for (std::size_t r = 1; r < 3; ++r) {
    ASSERT_EQ(lines[r].size(), values.size());
    for (std::size_t i = 0; i < values.size(); ++i) {
      char* end = nullptr;
      const double back = std::strtod(lines[r][i].c_str(), &end);
      EXPECT_EQ(*end, '\0') << lines[r][i];
      EXPECT_EQ(back, values[i]) << "written as " << lines[r][i];
    }
  }
}

TEST_F(coreCsvWriter, NegativeZeroAndNaNSurvive) {
  const fs::path p = dir_ / "special.csv";
  CsvWriter w(p);
  w.begin({"a", "b"});
  w.row(std::vector<double>{-0.0, std::numeric_limits<double>::quiet_NaN()});
  w.end();
  const auto lines = split_lines(slurp(p));
  ASSERT_EQ(lines.size(), 2u);
  ASSERT_EQ(lines[1].size(), 2u);
  const double z = std::strtod(lines[1][0].c_str(), nullptr);
  EXPECT_EQ(z, 0.0);
  EXPECT_TRUE(std::signbit(z)) << lines[1][0];
  EXPECT_TRUE(std::isnan(std::strtod(lines[1][1].c_str(), nullptr))) << lines[1][1];
}

TEST_F(coreCsvWriter, LargeFilesAreComplete) {
  // Many rows: several internal buffer flushes.
  const fs::path p = dir_ / "large.csv";
  constexpr int kRows = 30000;
  CsvWriter w(p);
  w.begin({"i", "x", "y"});
  for (int i = 0; i < kRows; ++i)
    w.row(std::vector<double>{static_cast<double>(i), std::sin(0.001 * i), 1.0 / (i + 1)});
  w.end();
  EXPECT_EQ(w.rows(), static_cast<std::size_t>(kRows));
  const auto lines = split_lines(slurp(p));
  ASSERT_EQ(lines.size(), static_cast<std::size_t>(kRows + 1));
  for (int i = 0; i < kRows; i += 997) {
    ASSERT_EQ(lines[i + 1].size(), 3u);
    EXPECT_EQ(std::strtod(lines[i + 1][0].c_str(), nullptr), static_cast<double>(i));
    EXPECT_EQ(std::strtod(lines[i + 1][1].c_str(), nullptr), std::sin(0.001 * i));
    EXPECT_EQ(std::strtod(lines[i + 1][2].c_str(), nullptr), 1.0 / (i + 1));
  }
  EXPECT_EQ(std::strtod(lines.back()[0].c_str(), nullptr), kRows - 1.0);
}

TEST_F(coreCsvWriter, IdenticalRowsGiveTheExpectedText) {
  // Each run writes the same bytes, and those bytes are the text written out here by hand: the
  // shortest decimal that reads back to the same double (0.1 + 0.2 is the double just above
  // 0.3, 0.30000000000000004; 1/3 and 2/3 need 16 significant digits; 1.1 * 1.1 is
  // 1.2100000000000002), integral values without a decimal point, and -0, inf, nan.
  auto write = [&](const fs::path& p) {
    CsvWriter w(p);
    w.begin({"t", "v", "w"});
    w.row(std::vector<double>{0.0, 1.0, -0.0});
    w.row(std::vector<double>{0.25, -0.5, 0.1 + 0.2});
    w.row(std::vector<double>{0.5, 1.0 / 3.0, 2.0 / 3.0});
    w.row(std::vector<double>{1.1 * 1.1, -42.0, 1024.0});
    w.row(std::vector<double>{std::numeric_limits<double>::infinity(),
                              -std::numeric_limits<double>::infinity(),
                              std::numeric_limits<double>::quiet_NaN()});
    w.end();
  };
  const std::string expected =
      "t,v,w\n"
      "0,1,-0\n"
      "0.25,-0.5,0.30000000000000004\n"
      "0.5,0.3333333333333333,0.6666666666666666\n"
      "1.2100000000000002,-42,1024\n"
      "inf,-inf,nan\n";
  write(dir_ / "a.csv");
  write(dir_ / "b.csv");
  EXPECT_EQ(slurp(dir_ / "a.csv"), expected);
  EXPECT_EQ(slurp(dir_ / "b.csv"), expected);
}

TEST_F(coreCsvWriter, UnwritablePathThrowsAtBegin) {
  CsvWriter w(dir_ / "no_such_dir" / "x.csv");
  EXPECT_THROW(w.begin({"t"}), std::runtime_error);
}

}  // namespace
}  // namespace vsclab
