// The lanes' cos for AVX2 (4 lanes, lane_cos.h): compiled with -mavx2 -mfma and
// -ffp-contract=off (core/CMakeLists.txt).
#include "vsclab/core/lane_batch.h"
// (lane_batch.h first, as in every lane unit)
#include "lane_cos.h"

namespace vsclab {

bool lane::libm_cos_avx2(const xsimd::batch<double, xsimd::avx2>& x,
                         xsimd::batch<double, xsimd::avx2>& y) {
  return detail::libm_cos_on<xsimd::avx2>(x, y);
}

template <>
bool detail::lane_cos_values<LaneArch::Avx2>(const double* x, double* y, std::size_t n) {
  return detail::libm_cos_values<xsimd::avx2>(x, y, n);
}

}  // namespace vsclab
