#pragma once
/// \file lane_sensor.h
/// (internal) The sensor's reading of a channel on the lanes (EnsembleSetup::lane_measure): what
/// CaseRun::measure gives one case (Sensor::measure, Sensor::with_noise), for W lanes, to the bit.
/// Included by ensemble_engine.h, after lane_batch.h.

#include <cstddef>

#include "ensemble_setup.h"

namespace vsclab::detail {

/// std::round (halves away from zero) on a batch. Below 2^52 in magnitude, t = (|x| + 2^52) − 2^52
/// is |x| rounded to the nearest integer, a half to the even one (exact: the sum's ulp is 1,
/// the lane units do not contract); a half rounded down (|x| − t = 0.5) goes one up, and the
/// result takes x's sign (−0.3 gives −0.0, as std::round). From 2^52 on, and for ±∞ and NaN,
/// x itself. (No trunc: its AVX-512 form draws a GCC 12 warning from avx512fintrin.h.)
template <class Batch>
Batch round_half_away(Batch x) {
  // xsimd's abs, copysign and select, found by argument-dependent lookup
  const Batch a = abs(x), big(0x1p52);
  const Batch t = (a + big) - big;
  const Batch r = select(a - t == Batch(0.5), t + Batch(1.0), t);
  return select(a < big, copysign(r, x), x);
}

/// The W lanes' reading of output y of channel c with their held noise n: an exact sensor's lane
/// y itself; the others y + n, and q·round((y + n)/q) where their quantization step q of the
/// channel is positive.
template <class Batch>
Batch lane_reading(const EnsembleSetup& s, std::size_t c, Batch y, Batch n) {
  Batch v = y + n;
  if (s.quantized) {
    const Batch q = Batch::load_unaligned(s.quant_step.data() + c * Batch::size);
    v = select(q > 0.0, q * round_half_away(v / q), v);
  }
  return select(Batch::load_unaligned(s.sensor_exact.data()) != 0.0, y, v);
}

/// round_half_away on the batches of Arch, for the tests: out[i] for x[i], n a multiple of W.
/// Defined in lanes_instances.inc.
template <LaneArch Arch>
void lane_round_of(const double* x, std::size_t n, double* out);

}  // namespace vsclab::detail
