#include "vsclab/core/spectrum.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <numbers>

namespace vsclab {

namespace {

// The transform works on split arrays (all real parts, then all imaginary parts) so that the
// butterflies of a stage are contiguous loads and stores the compiler vectorises. Every output
// value is computed by the same operations, in the same order, as the textbook interleaved
// radix-2 loop (w^k = exp(-2πik/n) from std::cos/std::sin, products written out, u ± v): the
// spectrum is the same to the last bit, only faster.

/// The twiddles of every stage, contiguous per stage: stage `len` (2, 4, …, n) uses
/// w^(k n/len), k < len/2, stored from index len/2 − 1 on (n − 1 values in all).
struct Twiddles {
  std::vector<double> re, im;
};

Twiddles make_twiddles(std::size_t n) {
  Twiddles t;
  std::vector<double> wr(n / 2), wi(n / 2);  // w^k, k < n/2
  for (std::size_t k = 0; k < n / 2; ++k) {
    const double ang = -2.0 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(n);
    wr[k] = std::cos(ang), wi[k] = std::sin(ang);
  }
  t.re.resize(n > 1 ? n - 1 : 0);
  t.im.resize(t.re.size());
  for (std::size_t len = 2; len <= n; len <<= 1) {
    const std::size_t half = len / 2, stride = n / len;
    for (std::size_t k = 0; k < half; ++k) t.re[half - 1 + k] = wr[k * stride], t.im[half - 1 + k] = wi[k * stride];
  }
  return t;
}

/// The Hann window of n samples, 0.5 − 0.5 cos(2πi/(n − 1)).
std::vector<double> make_hann(std::size_t n) {
  std::vector<double> w(n);
  for (std::size_t i = 0; i < n; ++i)
    w[i] = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(n - 1));
  return w;
}

/// The tables depend only on the sizes, and a study uses few sizes: they are computed once per
/// size (the trigonometry was most of the cost of a spectrum) and shared, read-only, by every
/// thread. A handful of sizes is kept; a table in use stays alive through its shared_ptr.
template <class T, T (*Make)(std::size_t)>
std::shared_ptr<const T> cached(std::size_t n) {
  static std::mutex mutex;
  static std::map<std::size_t, std::shared_ptr<const T>> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  auto it = cache.find(n);
  if (it != cache.end()) return it->second;
  if (cache.size() >= 8) cache.clear();
  auto made = std::make_shared<const T>(Make(n));
  cache.emplace(n, made);
  return made;
}

/// One stage: the butterflies of the block [a, a + len) with the stage's twiddles.
[[gnu::always_inline]] inline void stage_body(double* __restrict re, double* __restrict im, std::size_t len,
                                              const double* __restrict wr, const double* __restrict wi) {
  const std::size_t half = len / 2;
  double* __restrict vre = re + half;
  double* __restrict vim = im + half;
  for (std::size_t k = 0; k < half; ++k) {
    const double cr = wr[k], ci = wi[k];
    const double xr = vre[k], xi = vim[k];
    const double vr = xr * cr - xi * ci, vi = xr * ci + xi * cr;
    const double ur = re[k], ui = im[k];
    re[k] = ur + vr, im[k] = ui + vi;
    vre[k] = ur - vr, vim[k] = ui - vi;
  }
}

using StageFn = void (*)(double*, double*, std::size_t, const double*, const double*);

void stage_generic(double* re, double* im, std::size_t len, const double* wr, const double* wi) {
  stage_body(re, im, len, wr, wi);
}

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
// The same loop compiled for AVX2 (4 butterflies per instruction instead of 2), chosen at run
// time. AVX2 brings no fused multiply-add (that is the separate FMA extension, not enabled
// here), so every lane computes exactly the products, sums and differences above: the values
// are the same bits as the generic code's.
__attribute__((target("avx2"))) void stage_avx2(double* re, double* im, std::size_t len, const double* wr,
                                                const double* wi) {
  stage_body(re, im, len, wr, wi);
}
StageFn pick_stage() { return __builtin_cpu_supports("avx2") ? stage_avx2 : stage_generic; }
#else
StageFn pick_stage() { return stage_generic; }
#endif

/// The first two stages (len 2 and 4) of every block of four, whose loops over k are too short
/// to vectorise: the same butterflies, written out.
void first_stages(double* re, double* im, std::size_t n, const Twiddles& w) {
  const double c1r = w.re[0], c1i = w.im[0];  // len 2: w^0
  auto fly = [](double* r, double* i, std::size_t a, std::size_t b, double cr, double ci) {
    const double xr = r[b], xi = i[b];
    const double vr = xr * cr - xi * ci, vi = xr * ci + xi * cr;
    const double ur = r[a], ui = i[a];
    r[a] = ur + vr, i[a] = ui + vi;
    r[b] = ur - vr, i[b] = ui - vi;
  };
  if (n == 2) {
    fly(re, im, 0, 1, c1r, c1i);
    return;
  }
  const double c2r0 = w.re[1], c2i0 = w.im[1], c2r1 = w.re[2], c2i1 = w.im[2];  // len 4: w^0, w^(n/4)
  for (std::size_t a = 0; a < n; a += 4) {
    fly(re, im, a, a + 1, c1r, c1i);
    fly(re, im, a + 2, a + 3, c1r, c1i);
    fly(re, im, a, a + 2, c2r0, c2i0);
    fly(re, im, a + 1, a + 3, c2r1, c2i1);
  }
}

/// The stages 8 … len of the block [a, a + len), depth first so that a block that fits in the
/// cache is finished before the next one is touched. The butterflies and their twiddles are
/// those of the usual iterative loop, in another order across independent blocks: the result
/// is the same.
void butterflies(double* re, double* im, std::size_t len, const Twiddles& w, StageFn stage) {
  constexpr std::size_t kInCache = 1024;  // 16 KiB of data
  if (len <= kInCache) {
    for (std::size_t l = 8; l <= len; l <<= 1)
      for (std::size_t i = 0; i < len; i += l) stage(re + i, im + i, l, w.re.data() + l / 2 - 1, w.im.data() + l / 2 - 1);
    return;
  }
  butterflies(re, im, len / 2, w, stage);
  butterflies(re + len / 2, im + len / 2, len / 2, w, stage);
  stage(re, im, len, w.re.data() + len / 2 - 1, w.im.data() + len / 2 - 1);
}

/// The transform of the split arrays re, im of size n (a power of two), already in bit-reversed
/// order.
void transform_bit_reversed(double* re, double* im, std::size_t n) {
  if (n < 2) return;
  const auto w = cached<Twiddles, make_twiddles>(n);
  static const StageFn stage = pick_stage();
  first_stages(re, im, n, *w);
  butterflies(re, im, n, *w, stage);
}

std::size_t reverse_bits(std::size_t v, unsigned bits) {
  std::size_t r = 0;
  for (unsigned i = 0; i < bits; ++i) r = (r << 1) | ((v >> i) & 1u);
  return r;
}

/// dst[rev(i)] = src[i] for i < 2^p, rev reversing p bits. Scattered one by one, the stores
/// miss the cache at nearly every element; here (Carter and Gatlin's COBRA) i is split into
/// [a | c | b] with a and b of 3 bits, rev(i) = [rev b | rev c | rev a], and for every middle
/// part c an 8 × 8 tile is read as 8 whole source lines and written as 8 whole destination lines.
void bit_reversed_copy(const double* src, double* dst, unsigned p) {
  constexpr unsigned q = 3;
  constexpr std::size_t Q = std::size_t{1} << q;
  if (p < 2 * q) {
    for (std::size_t i = 0; i < (std::size_t{1} << p); ++i) dst[reverse_bits(i, p)] = src[i];
    return;
  }
  const unsigned pc = p - 2 * q, hi = p - q;
  std::size_t rq[Q];
  for (std::size_t b = 0; b < Q; ++b) rq[b] = reverse_bits(b, q);
  double tile[Q][Q];
  for (std::size_t c = 0; c < (std::size_t{1} << pc); ++c) {
    const std::size_t rc = reverse_bits(c, pc);
    for (std::size_t a = 0; a < Q; ++a)
      for (std::size_t b = 0; b < Q; ++b) tile[rq[a]][b] = src[(a << hi) | (c << q) | b];
    for (std::size_t b = 0; b < Q; ++b)
      for (std::size_t a = 0; a < Q; ++a) dst[(rq[b] << hi) | (rc << q) | a] = tile[a][b];
  }
}

}  // namespace

void fft(std::vector<std::complex<double>>& a) {
  const std::size_t n = a.size();
  std::vector<double> re(n), im(n);
  for (std::size_t i = 0, j = 0; i < n; ++i) {  // bit reversal: position j = rev(i) gets a[i]
    re[j] = a[i].real(), im[j] = a[i].imag();
    std::size_t bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
  }
  transform_bit_reversed(re.data(), im.data(), n);
  for (std::size_t i = 0; i < n; ++i) a[i] = {re[i], im[i]};
}

double dominant_frequency_hz(const std::vector<double>& x, double dt, double min_hz) {
  const std::size_t n = x.size();
  if (n < 8) return 0.0;
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(n);
  std::size_t m = 1;
  while (m < n) m <<= 1;
  // The windowed signal, zero-padded to m, then put in bit-reversed order; imaginary parts 0.
  // The 24 m bytes live in a per-thread scratch buffer that is reused: freshly allocated at
  // every call, the megabytes came back from the kernel page by page (page faults cost more
  // than the transform).
  thread_local std::vector<double> scratch;
  if (scratch.size() < 3 * m) scratch.assign(3 * m, 0.0);
  double* const re = scratch.data();
  double* const im = re + m;
  double* const windowed = im + m;
  {
    const auto hann = cached<std::vector<double>, make_hann>(n);
    const double* w = hann->data();
    for (std::size_t i = 0; i < n; ++i) windowed[i] = (x[i] - mean) * w[i];
    std::fill(windowed + n, windowed + m, 0.0);
  }
  unsigned p = 0;
  while ((std::size_t{1} << p) < m) ++p;
  bit_reversed_copy(windowed, re, p);
  std::fill(im, im + m, 0.0);
  transform_bit_reversed(re, im, m);
  auto mag = [&](std::size_t k) { return std::abs(std::complex<double>(re[k], im[k])); };
  const double df = 1.0 / (static_cast<double>(m) * dt);
  const auto k_min =
      static_cast<std::size_t>(std::ceil(std::max(2.0 / (static_cast<double>(n) * dt), min_hz) / df));
  const std::size_t k0 = std::max<std::size_t>(k_min, 1);
  // The first bin of largest |a_k| (std::abs, as always). The squared magnitudes, cheap and
  // within a few ulps of |a_k|², rule out every bin that cannot be that maximum; std::abs is
  // then evaluated on the few that remain, in order, with the same strict comparison.
  double max2 = 0.0;
  for (std::size_t k = k0; k < m / 2; ++k) max2 = std::max(max2, re[k] * re[k] + im[k] * im[k]);
  const bool prefilter = std::isfinite(max2) && max2 > 1e-280;  // else: no under/overflow margin
  const double floor2 = prefilter ? max2 * (1.0 - 1e-9) : 0.0;
  std::size_t best = 0;
  double best_mag = 0.0;
  for (std::size_t k = k0; k < m / 2; ++k) {
    if (prefilter && !(re[k] * re[k] + im[k] * im[k] >= floor2)) continue;
    const double a = mag(k);
    if (a > best_mag) best_mag = a, best = k;
  }
  if (best == 0 || best_mag <= 0.0) return 0.0;
  double shift = 0.0;
  if (best + 1 < m / 2 && best > k_min) {  // interpolate only between considered bins
    const double l = std::log(mag(best - 1) + 1e-300), c = std::log(best_mag), r = std::log(mag(best + 1) + 1e-300);
    const double den = l - 2.0 * c + r;
    if (den < 0.0) shift = std::clamp(0.5 * (l - r) / den, -0.5, 0.5);
  }
  return (static_cast<double>(best) + shift) * df;
}

}  // namespace vsclab
