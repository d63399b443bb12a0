#pragma once
/// \file lane_spectrum.h
/// (internal) dominant_frequency_hz (spectrum.h) of W signals at once, one per lane of a SIMD
/// batch: each lane gets the bits of dominant_frequency_hz on its own signal. Instantiated in
/// the per-architecture units (lanes_instances.inc), for the ensemble's metrics at the end of a
/// run (BasicMetricsAccumulator::lane_spectra), where each lane's spectrum used to be a
/// transform of its own.
///
/// The mean, the window and the transform run on the batches; the transform is Eigen's kissfft
/// (unsupported/Eigen/src/FFT/ei_kissfft_impl.h, the back end of dominant_frequency_hz's FFT)
/// operation for operation, with its own plan and twiddles (half_spectrum_plan):
///   - the real input of m points as a complex transform of m/2 points (`work`, the recursive
///     decimation in time with the radix-4 and radix-2 butterflies `bfly4` and `bfly2`: the
///     only radices of a power of two), then the recombination into the bins 0 … m/2 (`fwd`);
///   - every complex product as the compiler writes std::complex<double>'s (C99 Annex G):
///     (a·c − b·d, a·d + b·c), each product and sum rounded on its own (the units are compiled
///     without FMA contraction, the baseline unit has no FMA), and Annex G's recomputation only
///     when both parts are NaN, which finite inputs far from overflow never give. So a lane whose
///     signal is not finite, or has a value above 1e250, takes dominant_frequency_hz itself.
/// The peak search runs on the batches too (lane_peaks: the magnitudes with glibc's hypot
/// written out, the first largest bin, the smoothed maximum), but for each lane's median and
/// interpolation (peak_of_band, shared with the scalar path).

#include <array>
#include <bit>
#include <cmath>
#include <complex>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <utility>
#include <vector>

#include "spectrum_parts.h"
#include "vsclab/core/counter_random.h"
#include "vsclab/core/lane_batch.h"
#include "vsclab/core/spectrum.h"

namespace vsclab::detail {

/// Eigen kissfft's forward transform of real input (kissfft_impl::fwd, m divisible by 4) on
/// batches T, one signal per lane, with the plan of half_spectrum_plan(m).
template <class T>
class LaneHalfSpectrum {
 public:
  explicit LaneHalfSpectrum(const HalfSpectrumPlan& p) : p_(p), ncfft_(p.m / 2) {}

  /// The bins 0 … m/2 of the real signals w(0), …, w(m − 1) (batches) into re and im (m/2 + 1
  /// batches each). w(i) is read once for each i.
  template <class Input>
  void operator()(const Input& w, T* re, T* im) const {
    work(0, re, im, w, 0, 1);
    const std::size_t n2 = ncfft_ / 2;
    const std::complex<double>* rtw = p_.real_twiddles;
    const T dc = re[0] + im[0], nyquist = re[0] - im[0];
    for (std::size_t k = 1; k <= n2; ++k) {
      const T pr = re[k], pi = im[k];                     // fpk
      const T nr = re[ncfft_ - k], ni = -im[ncfft_ - k];  // fpnk = conj(dst[ncfft − k])
      const T f1r = pr + nr, f1i = pi + ni, f2r = pr - nr, f2i = pi - ni;
      T tr, ti;
      mul(f2r, f2i, rtw[k - 1], tr, ti);
      re[k] = (f1r + tr) * 0.5;
      im[k] = (f1i + ti) * 0.5;
      re[ncfft_ - k] = (f1r - tr) * 0.5;
      im[ncfft_ - k] = -(f1i - ti) * 0.5;
    }
    re[0] = dc, im[0] = T(0.0);
    re[ncfft_] = nyquist, im[ncfft_] = T(0.0);
  }

 private:
  /// (ar + i ai)(b): std::complex<double>'s product, each operation rounded.
  static void mul(const T& ar, const T& ai, const std::complex<double>& b, T& rr, T& ri) {
    const double br = b.real(), bi = b.imag();
    rr = ar * br - ai * bi;
    ri = ar * bi + ai * br;
  }

  /// kiss_cpx_fft::work: the transform of the complex values xin = (w(2j), w(2j + 1)),
  /// j = in, in + fstride, … into out[0 … p·m) at stage `stage`.
  template <class Input>
  void work(std::size_t stage, T* ore, T* oim, const Input& w, std::size_t in,
            std::size_t fstride) const {
    const auto p = static_cast<std::size_t>(p_.radix[stage]);
    const auto m = static_cast<std::size_t>(p_.remainder[stage]);
    if (m > 1) {
      for (std::size_t q = 0; q < p; ++q, in += fstride)
        work(stage + 1, ore + q * m, oim + q * m, w, in, fstride * p);
    } else {
      for (std::size_t q = 0; q < p; ++q, in += fstride) ore[q] = w(2 * in), oim[q] = w(2 * in + 1);
    }
    if (p == 2)
      bfly2(ore, oim, fstride, m);
    else
      bfly4(ore, oim, fstride, m);
  }

  void bfly2(T* re, T* im, std::size_t fstride, std::size_t m) const {
    for (std::size_t k = 0; k < m; ++k) {
      T tr, ti;
      mul(re[m + k], im[m + k], p_.twiddles[k * fstride], tr, ti);
      re[m + k] = re[k] - tr, im[m + k] = im[k] - ti;
      re[k] = re[k] + tr, im[k] = im[k] + ti;
    }
  }

  void bfly4(T* re, T* im, std::size_t fstride, std::size_t m) const {
    const std::complex<double>* tw = p_.twiddles;
    for (std::size_t k = 0; k < m; ++k) {
      T s0r, s0i, s1r, s1i, s2r, s2i;
      mul(re[k + m], im[k + m], tw[k * fstride], s0r, s0i);
      mul(re[k + 2 * m], im[k + 2 * m], tw[k * fstride * 2], s1r, s1i);
      mul(re[k + 3 * m], im[k + 3 * m], tw[k * fstride * 3], s2r, s2i);
      const T s5r = re[k] - s1r, s5i = im[k] - s1i;
      re[k] = re[k] + s1r, im[k] = im[k] + s1i;
      const T s3r = s0r + s2r, s3i = s0i + s2i;
      // scratch[4] = s0 − s2, then (imag · 1, −real · 1): the forward transform's factor −i.
      const T s4r = (s0i - s2i) * 1.0, s4i = -(s0r - s2r) * 1.0;
      re[k + 2 * m] = re[k] - s3r, im[k + 2 * m] = im[k] - s3i;
      re[k] = re[k] + s3r, im[k] = im[k] + s3i;
      re[k + m] = s5r + s4r, im[k + m] = s5i + s4i;
      re[k + 3 * m] = s5r - s4r, im[k + 3 * m] = s5i - s4i;
    }
  }

  const HalfSpectrumPlan& p_;
  std::size_t ncfft_;
};

/// glibc's hypot on the batches, on its common path: |z| = hypot(re, im) as std::abs of a
/// std::complex<double> computes it (glibc 2.36, sysdeps/ieee754/dbl-64/e_hypot.c, in the
/// variant without FMA that Debian 12's libm.so.6 holds), operation for operation as its
/// disassembly shows: ax ≥ ay the magnitudes; ax + ay when ay ≤ 2^-54 ax; otherwise
/// h = √(ax² + ay²) corrected by (t1 + t2)/(2h), with t1, t2 of its two cases. `other` marks
/// the lanes off that path (ax above 2^511, ay below 2^-459, not finite), which take std::abs.
template <class B>
B hypot_common_path(const B& re, const B& im, typename B::batch_bool_type& other) {
  const B x = xsimd::abs(re), y = xsimd::abs(im);
  const auto swap = y > x;
  const B ax = xsimd::select(swap, y, x), ay = xsimd::select(swap, x, y);
  other = (!(ax <= B(0x1.fffffffffffffp+1023))) | (ax > B(0x1p+511)) | (B(0x1p-459) > ay);
  const auto sum = B(0x1p-54) * ax >= ay;
  const B h = lane::Ops<B>::sqrt(ax * ax + ay * ay), two_ay = ay + ay;
  const auto near_ay = !(two_ay < h);  // h ≤ 2 ay
  const B da = h - ay, gap = ax - ay;
  const B ta = ((da + da) - ax) * ax + (da - (gap + gap)) * da;
  const B dx = h - ax;
  const B tb = (dx + dx) * (ax - two_ay) + ((B(4.0) * dx - ay) * ay + dx * dx);
  const B r = h - xsimd::select(near_ay, ta, tb) / (h + h);
  return xsimd::select(sum, ax + ay, r);
}

/// Whether hypot_common_path gives std::abs's bits here (another libm may compute otherwise):
/// checked once, on a fixed sample of every path and of both sides of its bounds.
template <class B>
bool verified_hypot() {
  static const bool ok = [] {
    constexpr std::size_t W = B::size;
    std::uint64_t draw = 0;  // the sample: counter_uniform of a fixed seed, one index per draw
    const auto uniform = [&draw] { return counter_uniform(0x2545f4914f6cdd1dULL, 0, draw++); };
    const auto below = [&](int k) { return static_cast<int>(uniform() * k); };  // 0 … k − 1
    alignas(B::arch_type::alignment()) std::array<double, W> xs, ys, rs;
    for (int i = 0; i < 40000; ++i) {
      for (std::size_t l = 0; l < W; ++l) {
        const double u = uniform();
        const double x = std::ldexp(1.0 + u, below(1040) - 520);
        const double ratios[] = {std::ldexp(u, -below(70)), 1.0 / std::sqrt(3.0), 1.0,
                                 0.5 + u * 1e-9};
        const double y = x * ratios[below(4)] * (1.0 + (u - 0.5) * 1e-12);
        xs[l] = below(2) ? -x : x;
        ys[l] = below(2) ? -y : y;
        if (below(2)) std::swap(xs[l], ys[l]);
      }
      typename B::batch_bool_type other;
      hypot_common_path(B::load_aligned(xs.data()), B::load_aligned(ys.data()), other)
          .store_aligned(rs.data());
      alignas(B::arch_type::alignment()) std::array<double, W> o;
      xsimd::select(other, B(1.0), B(0.0)).store_aligned(o.data());
      for (std::size_t l = 0; l < W; ++l) {
        const double want = std::abs(std::complex<double>(xs[l], ys[l]));
        if (o[l] == 0.0 &&
            std::bit_cast<std::uint64_t>(rs[l]) != std::bit_cast<std::uint64_t>(want))
          return false;
      }
    }
    return true;
  }();
  return ok;
}

/// std::abs(std::complex<double>(re, im)) on each lane, to the bit: hypot_common_path where
/// `exact` (verified_hypot), std::abs itself on the other lanes.
template <class B>
B lane_abs(const B& re, const B& im, bool exact) {
  typename B::batch_bool_type other(true);
  const B mag = exact ? hypot_common_path(re, im, other) : B(0.0);
  if (!xsimd::any(other)) return mag;
  alignas(B::arch_type::alignment()) std::array<double, B::size> a, b, c, o;
  mag.store_aligned(c.data());
  re.store_aligned(a.data()), im.store_aligned(b.data());
  xsimd::select(other, B(1.0), B(0.0)).store_aligned(o.data());
  for (std::size_t l = 0; l < B::size; ++l)
    if (o[l] != 0.0) c[l] = std::abs(std::complex<double>(a[l], b[l]));
  return B::load_aligned(c.data());
}

/// The peak search of dominant_frequency_hz for the lanes lanes[0 … nl) from their bins (re,
/// im: m/2 + 1 batches, m = padded_length(n)): the magnitudes, the first largest bin and the
/// smoothed maximum on the batches, in the scalar order of each lane; then, lane by lane, the
/// band's median and the interpolation (peak_of_band).
template <class B>
void lane_peaks(const B* re, const B* im, std::size_t n, double dt_s, double min_hz,
                const std::array<std::size_t, B::size>& lanes, std::size_t nl,
                std::array<double, B::size>& out) {
  constexpr std::size_t W = B::size;
  using Lanes = std::array<double, W>;
  const BandStart bs = band_start(n, dt_s, min_hz);
  thread_local std::vector<B> mags;  // kept from run to run, as the transform's output
  if (mags.size() < bs.size) mags.resize(bs.size);
  const bool exact = verified_hypot<B>();
  B best(0.0), best_mag(0.0);
  alignas(B::arch_type::alignment()) Lanes a, b, c;
  for (std::size_t k = bs.k0; k < bs.m / 2; ++k) {
    const B mag = lane_abs(re[k], im[k], exact);
    mags[k - bs.k0] = mag;
    const auto larger = mag > best_mag;
    best_mag = xsimd::select(larger, mag, best_mag);
    best = xsimd::select(larger, B(static_cast<double>(k)), best);
  }
  // smoothed_maximum on the batches.
  const std::size_t w = std::min(kSmoothBins, bs.size);
  B sum(0.0), best_avg(0.0);
  for (std::size_t i = 0; i < bs.size; ++i) {
    sum = sum + mags[i];
    if (i >= w) sum = sum - mags[i - w];
    if (i + 1 >= w) best_avg = lane::max(best_avg, sum / static_cast<double>(w));
  }
  // Each lane's band, side by side (lane j's at band + j size), for its median.
  double* band = band_buffer(nl * bs.size);
  for (std::size_t i = 0; i < bs.size; ++i) {
    mags[i].store_aligned(a.data());
    for (std::size_t j = 0; j < nl; ++j) band[j * bs.size + i] = a[lanes[j]];
  }
  best.store_aligned(a.data()), best_mag.store_aligned(b.data()), best_avg.store_aligned(c.data());
  for (std::size_t j = 0; j < nl; ++j) {
    const std::size_t l = lanes[j];
    out[l] = peak_of_band(bs, band + j * bs.size, static_cast<std::size_t>(a[l]), b[l], c[l]);
  }
}

/// dominant_frequency_hz(x_l, dt_s, min_hz) of the signals x_l held in the lanes of `x`
/// (n batches), into out[l], for the lanes l where `want[l]`.
template <class B>
void lane_dominant_frequencies(const std::vector<B>& x, double dt_s, double min_hz,
                               const std::array<bool, B::size>& want,
                               std::array<double, B::size>& out) {
  constexpr std::size_t W = B::size;
  using Lanes = std::array<double, W>;
  const std::size_t n = x.size();
  // Lanes that take the scalar function: fewer than 8 samples, a value that is not finite or
  // one above 1e250 (NaN is looked for on its own: the maximum skips it); all of them if the
  // plan had another radix than 4 and 2 (a power of two's are those).
  std::array<bool, W> scalar{};
  const std::size_t m = padded_length(n), nb = m / 2 + 1;
  const HalfSpectrumPlan* plan = n < 8 ? nullptr : &half_spectrum_plan(m);
  bool radix_ok = plan != nullptr;
  for (std::size_t s = 0; plan && s < plan->stages; ++s)
    radix_ok = radix_ok && (plan->radix[s] == 2 || plan->radix[s] == 4);
  if (!radix_ok) {
    scalar.fill(true);
  } else {
    B big(0.0);
    auto nan = xsimd::batch_bool<double, typename B::arch_type>(false);
    for (const B& v : x) big = lane::max(big, xsimd::abs(v)), nan = nan | (v != v);
    alignas(B::arch_type::alignment()) Lanes b, f;
    big.store_aligned(b.data());
    xsimd::select(nan, B(1.0), B(0.0)).store_aligned(f.data());
    for (std::size_t l = 0; l < W; ++l) scalar[l] = !(b[l] <= 1e250) || f[l] != 0.0;
  }
  std::array<std::size_t, W> lanes{};  // the lanes transformed on the batches: lanes[0 … nl)
  std::size_t nl = 0;
  for (std::size_t l = 0; l < W; ++l) {
    if (!want[l] || !scalar[l]) continue;
    std::vector<double> v(n);
    alignas(B::arch_type::alignment()) Lanes a;
    for (std::size_t i = 0; i < n; ++i) x[i].store_aligned(a.data()), v[i] = a[l];
    out[l] = dominant_frequency_hz(v, dt_s, min_hz);
  }
  for (std::size_t l = 0; l < W; ++l)
    if (want[l] && !scalar[l]) lanes[nl++] = l;
  if (nl == 0) return;
  B mean(0.0);
  for (const B& v : x) mean = mean + v;
  mean = mean / static_cast<double>(n);
  const double* hann = hann_window(n);
  // The transform's output, kept by the thread from run to run (fresh pages at every run cost
  // more than the transform saves); its input, the windowed and zero-padded signals, computed
  // where the transform reads them.
  thread_local std::vector<B> re, im;
  if (re.size() < nb) re.resize(nb), im.resize(nb);
  const auto windowed = [&](std::size_t i) { return i < n ? (x[i] - mean) * hann[i] : B(0.0); };
  const LaneHalfSpectrum<B> transform(*plan);
  transform(windowed, re.data(), im.data());
  lane_peaks(re.data(), im.data(), n, dt_s, min_hz, lanes, nl, out);
}

}  // namespace vsclab::detail
