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
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "vsclab/core/lanes.h"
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
  /// σ of `lanes` — W surfaces of this one's type, this one among them, on a measurement of
  /// `num_measured` channels — side by side for the ensemble path (lanes.h), or null when the
  /// type has no lane path for `arch` or the lanes differ in a choice (an error surface's
  /// channel). Default: null.
  std::unique_ptr<const LaneSurface> make_lanes(std::span<const Surface* const> lanes,
                                                int num_measured, LaneArch arch) const {
    return do_make_lanes(lanes, num_measured, arch);
  }

 protected:
  Surface(std::string type_name, int num_outputs);
  /// make_lanes() for a surface type S with a lane path (S::sigma_t over S's coefficients):
  /// every lane an S that `same(first, lane)` accepts, or null.
  template <class S, class Same>
  static std::unique_ptr<const LaneSurface> lanes_of_type(std::span<const Surface* const> lanes,
                                                          int num_measured, LaneArch arch,
                                                          Same same) {
    const auto* first = dynamic_cast<const S*>(lanes[0]);
    std::vector<const S*> typed;
    for (const Surface* s : lanes) {
      const auto* t = dynamic_cast<const S*>(s);
      if (!first || !t || !same(*first, *t)) return nullptr;
      typed.push_back(t);
    }
    const std::span<const S* const> all(typed);
    const auto n = static_cast<std::size_t>(num_measured);
#if VSCLAB_HAVE_LANES
    if (arch == LaneArch::Avx2) return make_lane_surface<S, LaneArch::Avx2>(all, n);
    if (arch == LaneArch::Avx512) return make_lane_surface<S, LaneArch::Avx512>(all, n);
#else
    (void)all, (void)n, (void)arch;
#endif
    return nullptr;
  }

 private:
  virtual void do_check_channels(int num_measured) const = 0;
  virtual void do_evaluate(ConstSpan measured, ConstSpan reference, Span sigma) const = 0;
  virtual std::unique_ptr<const LaneSurface> do_make_lanes(std::span<const Surface* const>, int,
                                                           LaneArch) const {
    return nullptr;
  }
  std::string type_name_;
  int num_outputs_;
};

}  // namespace vsclab
