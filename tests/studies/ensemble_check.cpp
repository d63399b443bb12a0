#include "ensemble_check.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <filesystem>

#include "../core/lane_test_support.h"
#include "vsclab/core/ensemble.h"
#include "vsclab/studies/builtin.h"

namespace vsclab::test {

std::vector<LaneArch> archs() { return vsclab_test::lane_archs(); }

std::vector<std::size_t> sweep_runs(const PreparedStudy& ps, const std::string& sweep) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < ps.study.runs.size(); ++i)
    if (ps.study.runs[i].sweep == sweep) out.push_back(i);
  return out;
}

std::vector<std::size_t> runs_named(const PreparedStudy& ps, const std::string& prefix) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < ps.study.runs.size(); ++i)
    if (ps.study.runs[i].name.rfind(prefix, 0) == 0) out.push_back(i);
  return out;
}

PreparedStudy load_data(const std::string& name) {
  return load_study(
      std::filesystem::path(VSCLAB_SOURCE_DIR) / "tests" / "studies" / "data" / (name + ".toml"),
      builtin_catalog());
}

void expect_same(const Simulator& sim, const RunResult& a, const RunResult& b,
                 const std::string& what) {
  EXPECT_EQ(a.ok, b.ok) << what;
  EXPECT_EQ(a.reason, b.reason) << what;
  EXPECT_EQ(a.steps, b.steps) << what;
  EXPECT_EQ(std::bit_cast<std::uint64_t>(a.t_stop_s), std::bit_cast<std::uint64_t>(b.t_stop_s))
      << what;
  for (const MetricDescription& m : sim.metric_descriptions())
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a.metrics.value(m.name)),
              std::bit_cast<std::uint64_t>(b.metrics.value(m.name)))
        << what << ": " << m.name << " " << a.metrics.value(m.name) << " vs "
        << b.metrics.value(m.name);
  ASSERT_EQ(a.metrics.aux_at_max.size(), b.metrics.aux_at_max.size()) << what;
  for (std::size_t i = 0; i < a.metrics.aux_at_max.size(); ++i)
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a.metrics.aux_at_max[i]),
              std::bit_cast<std::uint64_t>(b.metrics.aux_at_max[i]))
        << what << ": aux " << a.metrics.aux_names[i];
  const auto same = [&](double x, double y, const std::string& field) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(x), std::bit_cast<std::uint64_t>(y))
        << what << ": " << field << " " << x << " vs " << y;
  };
  const auto same_aux = [&](const std::vector<double>& x, const std::vector<double>& y,
                            const std::string& field) {
    ASSERT_EQ(x.size(), y.size()) << what << ": " << field;
    for (std::size_t i = 0; i < x.size(); ++i)
      same(x[i], y[i], field + "." + a.metrics.aux_names.at(i));
  };
  // Two lists of exceedances or profile windows, entry by entry: what both hold (their span,
  // peak time and aux at the peak), then `own(x, y, at)`, what each kind holds besides.
  const auto same_windows = [&](const auto& xs, const auto& ys, const std::string& kind,
                                const auto& own) {
    ASSERT_EQ(xs.size(), ys.size()) << what << ": " << kind << "s";
    for (std::size_t i = 0; i < xs.size(); ++i) {
      const auto &x = xs[i], &y = ys[i];
      const std::string at = kind + " " + std::to_string(i);
      same(x.t_start_s, y.t_start_s, at + " t_start_s");
      same(x.t_end_s, y.t_end_s, at + " t_end_s");
      same(x.t_peak_s, y.t_peak_s, at + " t_peak_s");
      same_aux(x.aux_at_peak, y.aux_at_peak, at + " aux_at_peak");
      own(x, y, at);
    }
  };
  same_windows(a.metrics.exceedances, b.metrics.exceedances, "exceedance",
               [&](const Exceedance& x, const Exceedance& y, const std::string& at) {
                 same(x.peak_abs_error, y.peak_abs_error, at + " peak_abs_error");
               });
  same_windows(a.metrics.profile, b.metrics.profile, "profile window",
               [&](const ProfileWindow& x, const ProfileWindow& y, const std::string& at) {
                 same(x.max_abs_error, y.max_abs_error, at + " max_abs_error");
                 same(x.rms_error, y.rms_error, at + " rms_error");
               });
}

int check(const PreparedStudy& ps, const std::vector<std::size_t>& idx, LaneArch arch) {
  const auto w = static_cast<std::size_t>(lane_width(arch));
  int ensembles = 0;
  for (std::size_t start = 0; start < idx.size(); start += w) {
    std::vector<const Simulator*> group;
    for (std::size_t j = start; j < std::min(idx.size(), start + w); ++j)
      group.push_back(&ps.simulators[idx[j]]);
    const auto e = Ensemble::make(group, arch);
    if (!e) {
      ADD_FAILURE() << "no ensemble for runs from " << ps.study.runs[idx[start]].name;
      continue;
    }
    EXPECT_EQ(e->size(), group.size());
    EXPECT_EQ(e->arch(), arch);
    ++ensembles;
    const std::vector<RunResult> lanes = e->run();
    EXPECT_EQ(lanes.size(), group.size());
    for (std::size_t j = 0; j < group.size() && j < lanes.size(); ++j) {
      const std::string what =
          std::string(to_string(arch)) + " " + ps.study.runs[idx[start + j]].name;
      const RunResult alone = group[j]->run();
      // The exceedance list and the error profile are switched on for every case checked, and
      // each has entries: their comparison below is not vacuous.
      if (alone.ok) {
        EXPECT_FALSE(alone.metrics.exceedances.empty()) << what;
        EXPECT_FALSE(alone.metrics.profile.empty()) << what;
      }
      expect_same(*group[j], alone, lanes[j], what);
    }
  }
  return ensembles;
}

int check_on_lanes(const PreparedStudy& ps, const std::vector<std::size_t>& idx, LaneArch arch,
                   const std::string& what, bool sources) {
  const auto w = static_cast<std::size_t>(lane_width(arch));
  for (std::size_t start = 0; start < idx.size(); start += w) {
    std::vector<const Simulator*> lanes;
    for (std::size_t j = start; j < std::min(idx.size(), start + w); ++j)
      lanes.push_back(&ps.simulators[idx[j]]);
    const auto e = Ensemble::make(lanes, arch);
    EXPECT_NE(e, nullptr) << what << " " << to_string(arch);
    if (e) {
      EXPECT_TRUE(e->samples_on_lanes()) << what << " " << to_string(arch) << " from " << start;
      if (sources) {
        EXPECT_TRUE(e->sources_on_lanes()) << what << " " << to_string(arch) << " from " << start;
      }
    }
  }
  return check(ps, idx, arch);
}

void expect_on_lanes(const PreparedStudy& ps, const std::vector<std::size_t>& idx,
                     const std::string& what, bool sources) {
  for (const LaneArch arch : archs()) {
    const auto w = static_cast<std::size_t>(lane_width(arch));
    EXPECT_EQ(check_on_lanes(ps, idx, arch, what, sources),
              static_cast<int>((idx.size() + w - 1) / w))
        << what << " " << to_string(arch);
  }
}

}  // namespace vsclab::test
