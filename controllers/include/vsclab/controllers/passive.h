#pragma once
/// \file passive.h
/// A constant command u = u0: the pantograph without control (a fixed wire force), or any
/// open-loop experiment.

#include "vsclab/core/controller.h"
#include "vsclab/core/params.h"

namespace vsclab {

struct PassiveParams {
  double u0 = 0.0;  ///< constant command [command unit]
  static const ParamSchema<PassiveParams>& schema();
};

class Passive final : public Controller {
 public:
  using Params = PassiveParams;
  static constexpr const char* kName = "passive";
  explicit Passive(const Params& p = {});
  const Params& params() const { return p_; }

 private:
  void do_reset(const ControllerSample&, Span, Span) const override {}
  void do_sample(const ControllerSample&, Span, ConstSpan, Span u) const override { u[0] = p_.u0; }
  Params p_;
};

}  // namespace vsclab
