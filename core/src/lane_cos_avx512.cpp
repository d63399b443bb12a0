// The lanes' cos for AVX-512F (8 lanes, lane_cos.h): compiled with -mavx512f -mfma and
// -ffp-contract=off (core/CMakeLists.txt).
#include "vsclab/core/lane_batch.h"
// (lane_batch.h first, as in every lane unit)
#include "lane_cos.h"

namespace vsclab {
template bool lane::libm_cos(const xsimd::batch<double, xsimd::avx512f>&,
                             xsimd::batch<double, xsimd::avx512f>&);
template bool lane::libm_sin(const xsimd::batch<double, xsimd::avx512f>&,
                             xsimd::batch<double, xsimd::avx512f>&);
template bool detail::lane_cos_values<LaneArch::Avx512>(const double*, double*, std::size_t);
template bool detail::lane_sin_values<LaneArch::Avx512>(const double*, double*, std::size_t);
}  // namespace vsclab
