// The lanes' cos for AVX-512F (8 lanes, lane_cos.h): compiled with -mavx512f -mfma and
// -ffp-contract=off (core/CMakeLists.txt).
#include "vsclab/core/lane_batch.h"
// (lane_batch.h first, as in every lane unit)
#include "lane_cos.h"

namespace vsclab {

bool lane::libm_cos_avx512(const xsimd::batch<double, xsimd::avx512f>& x,
                           xsimd::batch<double, xsimd::avx512f>& y) {
  return detail::libm_cos_on<xsimd::avx512f>(x, y);
}

template <>
bool detail::lane_cos_values<LaneArch::Avx512>(const double* x, double* y, std::size_t n) {
  return detail::libm_cos_values<xsimd::avx512f>(x, y, n);
}

}  // namespace vsclab
