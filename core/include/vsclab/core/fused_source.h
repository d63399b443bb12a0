#pragma once
/// \file fused_source.h
/// A source written once over the scalar type: `value_t<T>(coefficients, t)` gives r, ṙ and r̈
/// on T, double for one case (the source's evaluate()) and a SIMD batch for W lanes of an
/// ensemble (lane_batch.h's LaneSourceImpl), so that every lane gets its scalar run's bits.
/// The lanes share t; what differs from lane to lane is in the coefficients.
///
/// A source type S derives from FusedSource<S> and from LaneCoefficients<Names>
/// (coefficients.h), computes its coefficients by name in `static Coefficients<double>
/// coefficients_of(const Params&)`, which its constructor calls (coefficients.h), and writes
/// \code
///   template <class T>
///   static BasicSourceValue<T> value_t(const Coefficients<T>& c, double t);
/// \endcode
/// with lane::Ops<T> for the selects and the elementary functions (lanes.h). Its library
/// instantiates the lane units: vsclab_lane_components(... SIGNAL_SOURCES S).

#include <memory>
#include <span>

#include "vsclab/core/source.h"

namespace vsclab {

template <class S>
class FusedSource : public Source {
 protected:
  using Source::Source;

 private:
  SourceValue do_evaluate(double t) const final {
    return S::value_t(static_cast<const S&>(*this).coefficients(), t);
  }
  std::unique_ptr<const LaneSource> do_make_lanes(std::span<const Source* const> lanes,
                                                  LaneArch arch) const final {
    return lanes_of_type<S>(lanes, arch);
  }
};

}  // namespace vsclab
