#pragma once
/// \file source.h
/// A signal source: a function of time r(t), with its first and second time derivatives where
/// they exist in closed form. Sources give the reference of each measured channel and the
/// disturbances injected at the plant input and output (closed_loop.h). A source is immutable
/// and its evaluation is a pure `const` function of t: noise sources are counter-based, so a
/// source has no hidden state and a run is reproducible alone.
///
/// Registered like every component (catalog.h: `Catalog::sources`) with a parameter schema;
/// `vsclab describe sine` lists the parameters.

#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "vsclab/core/lanes.h"

namespace vsclab {

/// r(t), ṙ(t) and r̈(t) on T (double for one case, a SIMD batch for W lanes: fused_source.h).
/// Derivatives beyond Source::derivative_order() are 0 (not given).
template <class T>
struct BasicSourceValue {
  T value = T(0.0);
  T d1 = T(0.0);  ///< ṙ [unit/s]
  T d2 = T(0.0);  ///< r̈ [unit/s²]
};
using SourceValue = BasicSourceValue<double>;

class Source {
 public:
  Source(const Source&) = delete;
  Source& operator=(const Source&) = delete;
  virtual ~Source();

  const std::string& type_name() const { return type_name_; }
  /// How many time derivatives evaluate() gives in closed form: 0 (the value only), 1 (ṙ) or
  /// 2 (ṙ and r̈). Piecewise sources (step, square, a table) count the derivative almost
  /// everywhere: 0 on the pieces, the jumps left out.
  int derivative_order() const { return derivative_order_; }
  /// r, ṙ and r̈ at t (s).
  SourceValue evaluate(double t) const { return do_evaluate(t); }
  /// r, ṙ and r̈ of `lanes` — W sources of this one's type, this one among them — side by side
  /// for the ensemble path (lanes.h), or null when the type has no lane path for `arch`
  /// (fused_source.h gives a source one). Default: null.
  std::unique_ptr<const LaneSource> make_lanes(std::span<const Source* const> lanes,
                                               LaneArch arch) const {
    return do_make_lanes(lanes, arch);
  }

 protected:
  Source(std::string type_name, int derivative_order);
  /// make_lanes() for a source type S with a lane path (S::value_t over S's coefficients):
  /// every lane an S, or null.
  template <class S>
  static std::unique_ptr<const LaneSource> lanes_of_type(std::span<const Source* const> lanes,
                                                         LaneArch arch) {
    const std::vector<const S*> typed = all_of_type<S>(lanes);
    if (typed.empty()) return nullptr;
    const std::span<const S* const> all(typed);
#if VSCLAB_HAVE_LANES
    if (arch == LaneArch::Avx2) return make_lane_source<S, LaneArch::Avx2>(all);
    if (arch == LaneArch::Avx512) return make_lane_source<S, LaneArch::Avx512>(all);
#else
    (void)all, (void)arch;
#endif
    return nullptr;
  }
  /// make_lanes() for a source type S whose evaluation has no batch form (a table's search, a
  /// noise source's hash): every lane an S, evaluated lane by lane with S's own evaluate() —
  /// without a call through each lane's case — or null.
  template <class S>
  static std::unique_ptr<const LaneSource> lane_by_lane(std::span<const Source* const> lanes);

 private:
  /// Every lane as an S, or none when a lane is not one.
  template <class S>
  static std::vector<const S*> all_of_type(std::span<const Source* const> lanes) {
    std::vector<const S*> typed;
    for (const Source* s : lanes) {
      const auto* t = dynamic_cast<const S*>(s);
      if (!t) return {};
      typed.push_back(t);
    }
    return typed;
  }
  virtual SourceValue do_evaluate(double t) const = 0;
  virtual std::unique_ptr<const LaneSource> do_make_lanes(std::span<const Source* const>,
                                                          LaneArch) const {
    return nullptr;
  }
  std::string type_name_;
  int derivative_order_;
};

namespace detail {
/// Source::lane_by_lane's LaneSource: W sources of type S, each evaluated on its own.
template <class S>
class LaneByLaneSource final : public LaneSource {
 public:
  explicit LaneByLaneSource(std::vector<const S*> lanes) : lanes_(std::move(lanes)) {}
  void evaluate(double t, double* value, double* d1, double* d2) const override {
    for (std::size_t l = 0; l < lanes_.size(); ++l) {
      const SourceValue v = lanes_[l]->evaluate(t);
      value[l] = v.value;
      if (d1) d1[l] = v.d1;
      if (d2) d2[l] = v.d2;
    }
  }

 private:
  std::vector<const S*> lanes_;
};
}  // namespace detail

template <class S>
std::unique_ptr<const LaneSource> Source::lane_by_lane(std::span<const Source* const> lanes) {
  std::vector<const S*> typed = all_of_type<S>(lanes);
  if (typed.empty()) return nullptr;
  return std::make_unique<detail::LaneByLaneSource<S>>(std::move(typed));
}

}  // namespace vsclab
