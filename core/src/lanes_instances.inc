// The ensemble engine (ensemble_engine.h) for one instruction set, VSCLAB_LANE_ARCH: included by
// lanes_avx2.cpp and lanes_avx512.cpp, each compiled with its instruction set
// (vsclab_lane_units in core/CMakeLists.txt). The blocks' lane paths are instantiated in the
// units that vsclab_lane_components writes (the same file).
#include "vsclab/core/lane_batch.h"
// (lane_batch.h first: the engine's templates see its lane::Ops specialisations)
#include "ensemble_engine.h"

namespace vsclab::detail {
template std::unique_ptr<const Ensemble> make_lane_ensemble<VSCLAB_LANE_ARCH>(EnsembleSetup);

template <>
void lane_dominant_frequencies_of<VSCLAB_LANE_ARCH>(const double* x, std::size_t n, double dt_s,
                                                    double min_hz, double* out) {
  using B = LaneBatch<VSCLAB_LANE_ARCH>::type;
  std::vector<B> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = B::load_unaligned(x + i * B::size);
  std::array<bool, B::size> want;
  want.fill(true);
  std::array<double, B::size> f{};
  lane_dominant_frequencies(v, dt_s, min_hz, want, f);
  for (std::size_t l = 0; l < B::size; ++l) out[l] = f[l];
}

template <>
bool lane_abs_of<VSCLAB_LANE_ARCH>(const double* re, const double* im, std::size_t n, double* out) {
  using B = LaneBatch<VSCLAB_LANE_ARCH>::type;
  const bool exact = verified_hypot<B>();
  for (std::size_t i = 0; i + B::size <= n; i += B::size)
    lane_abs(B::load_unaligned(re + i), B::load_unaligned(im + i), exact).store_unaligned(out + i);
  return exact;
}

template <>
void lane_half_spectrum_of<VSCLAB_LANE_ARCH>(const double* w, std::size_t m, double* re,
                                             double* im) {
  using B = LaneBatch<VSCLAB_LANE_ARCH>::type;
  std::vector<B> v(m), r(m / 2 + 1), i(m / 2 + 1);
  for (std::size_t k = 0; k < m; ++k) v[k] = B::load_unaligned(w + k * B::size);
  const LaneHalfSpectrum<B> transform(half_spectrum_plan(m));
  transform([&v](std::size_t k) { return v[k]; }, r.data(), i.data());
  for (std::size_t k = 0; k <= m / 2; ++k)
    r[k].store_unaligned(re + k * B::size), i[k].store_unaligned(im + k * B::size);
}

template <>
void lane_schedule_values_of<VSCLAB_LANE_ARCH>(std::size_t n, const double* knots,
                                               const double* values, std::size_t m, const double* s,
                                               double* out) {
  using B = LaneBatch<VSCLAB_LANE_ARCH>::type;
  const auto k = [knots](std::size_t i) { return B::load_unaligned(knots + i * B::size); };
  const auto v = [values](std::size_t i) { return B::load_unaligned(values + i * B::size); };
  for (std::size_t j = 0; j < m; ++j)
    schedule_value(n, k, v, B::load_unaligned(s + j * B::size)).store_unaligned(out + j * B::size);
}

template <>
void lane_round_of<VSCLAB_LANE_ARCH>(const double* x, std::size_t n, double* out) {
  using B = LaneBatch<VSCLAB_LANE_ARCH>::type;
  for (std::size_t i = 0; i + B::size <= n; i += B::size)
    round_half_away(B::load_unaligned(x + i)).store_unaligned(out + i);
}
}  // namespace vsclab::detail
