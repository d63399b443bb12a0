#pragma once
/// \file sum_source.h
/// The sum of other sources, r = Σ r_i, with ṙ and r̈ as far as every term gives them
/// (derivative_order() = the smallest of the terms'). In a study file:
///   reference = { type = "sum", terms = [{ type = "constant", value = 1.0 },
///                                        { type = "sine", amplitude = 0.1, frequency_hz = 2.0 }] }
/// The terms are built first (by the study loader, or by a program), so `sum` has no parameter
/// schema of its own; its registry entry describes it and refuses to be built from parameters.
/// W sums evaluate on the lanes (make_lanes) when they have as many terms and each term's W
/// sources do: the terms' lane values added in the scalar sum's order.

#include <memory>
#include <vector>

#include "vsclab/core/source.h"

namespace vsclab {

class SumSource final : public Source {
 public:
  static constexpr const char* kName = "sum";
  /// Throws ConfigError for no term or an empty one.
  explicit SumSource(std::vector<std::shared_ptr<const Source>> terms);
  const std::vector<std::shared_ptr<const Source>>& terms() const { return terms_; }

 private:
  SourceValue do_evaluate(double t) const override;
  std::unique_ptr<const LaneSource> do_make_lanes(std::span<const Source* const> lanes,
                                                  LaneArch arch) const override;
  std::vector<std::shared_ptr<const Source>> terms_;
};

}  // namespace vsclab
