#pragma once
/// \file sweep_random.h
/// The random values of a Monte-Carlo sweep: counter-based, so a case's values depend only on
/// the study seed, the sweep, the key's group and the draw (or case) index — not on the order
/// cases run in, the thread count or the MPI rank count.

#include <cstdint>
#include <string>

#include "vsclab/studies/study_config.h"

namespace vsclab {

/// FNV-1a, 64 bits: a hash of a text that is the same on every platform and in every run (the
/// streams of the random keys, the fingerprints of run configurations).
std::uint64_t stable_hash(const std::string& text);

/// Names accepted for RandomParam::dist.
const std::vector<std::string>& random_distribution_names();

/// The value of `p` for stream `index` (the draw, or the case with common_random_numbers off):
///   uniform      a + (b − a)·u                 u ~ U[0, 1)
///   uniform_rel  base·(1 + a·(2u − 1))          ±a relative to the base run's value
///   normal       a + b·z                       z ~ N(0, 1) (Box–Muller on two uniforms)
///   normal_rel   base·(1 + a·z)
///   integers     a + ⌊(b − a + 1)·u⌋           a, a+1, …, b
/// u and z come from counter_uniform(seed, stream(sweep, group), index), so keys of one group
/// share them.
double draw_random(const RandomParam& p, std::uint64_t seed, const std::string& sweep,
                   std::uint64_t index);

}  // namespace vsclab
