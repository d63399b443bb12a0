#pragma once
/// \file surface.h
/// The sliding variable of a controller slot: σ = S(y_m, r), computed at every controller
/// sample from the measured outputs y_m and the reference r (one entry per measured channel:
/// closed_loop.h), and handed to the controller with the sample (ControllerSample::sigma).
/// Laws that act on a sliding variable (smc1, super_twisting, vsc2, twisting) read σ; the
/// default surface, σ = y_m,0 − r_0 (`error` on channel 0), is today's error of a scalar loop.
///
/// Registered like every component (`Catalog::surfaces`), configured in a study as the
/// `surface` table of the controller: `controller = { type = "smc1", K = 2.0,
/// surface = { type = "linear", c = [1.5, 1.0] } }` for σ = 1.5 (x1 − r) + (x2 − ṙ).

#include <cassert>
#include <string>

#include "vsclab/core/span.h"

namespace vsclab {

class Surface {
 public:
  Surface(const Surface&) = delete;
  Surface& operator=(const Surface&) = delete;
  virtual ~Surface();

  const std::string& type_name() const { return type_name_; }
  /// The size of σ.
  int num_outputs() const { return num_outputs_; }
  /// Throws ParamError (naming this surface's parameter) unless it can act on a measurement of
  /// `num_measured` channels: a `linear` surface needs one coefficient per channel.
  void check_channels(int num_measured) const { do_check_channels(num_measured); }
  /// σ from the measured outputs and the reference (both of the measurement's size).
  void evaluate(ConstSpan measured, ConstSpan reference, Span sigma) const {
    assert(measured.size() == reference.size());
    assert(static_cast<int>(sigma.size()) == num_outputs_);
    do_evaluate(measured, reference, sigma);
  }

 protected:
  Surface(std::string type_name, int num_outputs);

 private:
  virtual void do_check_channels(int num_measured) const = 0;
  virtual void do_evaluate(ConstSpan measured, ConstSpan reference, Span sigma) const = 0;
  std::string type_name_;
  int num_outputs_;
};

}  // namespace vsclab
