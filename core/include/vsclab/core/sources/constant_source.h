#pragma once
/// \file constant_source.h
/// r(t) = value, ṙ = r̈ = 0.

#include "vsclab/core/params.h"
#include "vsclab/core/source.h"

namespace vsclab {

struct ConstantSourceParams {
  double value = 0.0;  ///< [signal unit]
  static const ParamSchema<ConstantSourceParams>& schema();
};

class ConstantSource final : public Source {
 public:
  using Params = ConstantSourceParams;
  static constexpr const char* kName = "constant";
  explicit ConstantSource(const Params& p = {});
  const Params& params() const { return p_; }

 private:
  SourceValue do_evaluate(double) const override { return {p_.value, 0.0, 0.0}; }
  Params p_;
};

}  // namespace vsclab
