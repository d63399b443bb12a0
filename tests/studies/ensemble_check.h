#pragma once
/// \file ensemble_check.h
/// What the ensemble tests share (test_ensemble.cpp, test_ensemble_laws.cpp): the lane widths
/// this CPU and build run, bit equality of two runs' results, and a group of a study's runs
/// stepped as ensembles and one by one.

#include <cstddef>
#include <string>
#include <vector>

#include "vsclab/core/lanes.h"
#include "vsclab/core/simulator.h"
#include "vsclab/studies/study.h"

namespace vsclab::test {

/// The lane widths best_lane_arch() offers (lane_test_support.h's lane_archs()).
std::vector<LaneArch> archs();

/// The runs of `ps`'s sweep `sweep`, in the study's order.
std::vector<std::size_t> sweep_runs(const PreparedStudy& ps, const std::string& sweep);
/// The runs whose name starts with `prefix`, in the study's order.
std::vector<std::size_t> runs_named(const PreparedStudy& ps, const std::string& prefix);
/// The study tests/studies/data/<name>.toml with the built-in catalog.
PreparedStudy load_data(const std::string& name);

/// Every metric of `a` and `b` equal to the bit (NaN included), the exceedance list and the
/// error profile entry by entry, and the run's outcome.
void expect_same(const Simulator& sim, const RunResult& a, const RunResult& b,
                 const std::string& what);

/// Runs `idx` (indices into the study's runs, compatible) as ensembles of at most W cases and
/// one by one; returns how many ensembles ran.
int check(const PreparedStudy& ps, const std::vector<std::size_t>& idx, LaneArch arch);

/// check() of `idx`, with every ensemble of W of them sampling on the lanes
/// (Ensemble::samples_on_lanes) and, with `sources`, evaluating its sources on them
/// (Ensemble::sources_on_lanes); `what` names the cases in a failure.
int check_on_lanes(const PreparedStudy& ps, const std::vector<std::size_t>& idx, LaneArch arch,
                   const std::string& what, bool sources = false);

/// check_on_lanes() of `idx` on every lane width of archs(), each giving ⌈idx.size() / W⌉
/// ensembles.
void expect_on_lanes(const PreparedStudy& ps, const std::vector<std::size_t>& idx,
                     const std::string& what, bool sources = false);

}  // namespace vsclab::test
