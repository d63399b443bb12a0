#include "vsclab/core/spectrum.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <unsupported/Eigen/FFT>

#include "spectrum_parts.h"

namespace vsclab {
namespace {

/// An oscillation is clear when its largest bin is kLineFactor times the band's median (about
/// 14 dB: white noise over 30 000 bins reaches about 3.9 times), or when the magnitude averaged
/// over kSmoothBins bins reaches kBandFactor times it (about 10 dB: a broad hump).
constexpr double kLineFactor = 5.0;
constexpr double kBandFactor = 3.0;
constexpr double kNoPeak = std::numeric_limits<double>::quiet_NaN();

/// Eigen's kissfft with its plans in reach: the same plans and twiddles as the FFT's own back
/// end makes for a size (both are kissfft_impl<double>), for the lanes' transform.
struct PlanSource : Eigen::internal::kissfft_impl<double> {
  using kissfft_impl::get_plan;
  using kissfft_impl::real_twiddles;
};

/// One thread's transform and buffers, reused from call to call: Eigen's FFT keeps its plan
/// (twiddles, factorisation) per size, and a study computes many spectra of one size. The Hann
/// window is kept for the last length, whose cosines were most of the cost of a spectrum.
struct SpectrumWorkspace {
  Eigen::FFT<double> fft;
  std::vector<double> hann, windowed;
  std::vector<double> scratch;  ///< the magnitudes of the considered band (peak_frequency_hz)
  std::vector<std::complex<double>> bins;
  std::vector<double> lane_band;  ///< the lanes' bands (band_buffer)
  PlanSource plans;
  detail::HalfSpectrumPlan plan;  ///< the lanes' plan for the last length

  SpectrumWorkspace() { fft.SetFlag(Eigen::FFT<double>::HalfSpectrum); }
  const std::vector<double>& hann_of(std::size_t n) {
    if (hann.size() != n) {  // 0.5 − 0.5 cos(2πi/(n − 1))
      hann.resize(n);
      const double step = 2.0 * std::numbers::pi / static_cast<double>(n - 1);
      for (std::size_t i = 0; i < n; ++i)
        hann[i] = 0.5 - 0.5 * std::cos(step * static_cast<double>(i));
    }
    return hann;
  }
};

thread_local SpectrumWorkspace ws;

/// Whether the spectrum has an oscillation that stands clearly above its floor: the largest
/// bin `best` of the band [k0, k_end) is not on an edge of the band (a spectrum that only falls or
/// rises with frequency, such as a transient's, has its maximum there), and it is a line
/// kLineFactor times the band's median, or the magnitude averaged over kSmoothBins neighbouring
/// bins reaches kBandFactor times the median somewhere (`best_avg`, smoothed_maximum): a broad
/// chattering hump counts (a sampled relay's switching is not one line), white noise does not.
/// `band` holds the magnitudes of bins [k0, k_end) and is reordered.
bool clear_peak(double* band, std::size_t k0, std::size_t k_end, std::size_t best, double best_mag,
                double best_avg) {
  if (best == k0 || best + 1 >= k_end) return false;
  const std::size_t size = k_end - k0;
  std::nth_element(band, band + size / 2, band + size);
  const double median = band[size / 2];
  return best_mag >= kLineFactor * median || best_avg >= kBandFactor * median;
}

}  // namespace

namespace detail {

std::size_t padded_length(std::size_t n) {
  std::size_t m = 1;
  while (m < n) m <<= 1;
  return m;
}

const HalfSpectrumPlan& half_spectrum_plan(std::size_t m) {
  if (ws.plan.m != m) {
    const int ncfft = static_cast<int>(m / 2);
    auto& pd = ws.plans.get_plan(ncfft, false);
    ws.plan = {m,
               pd.m_twiddles.data(),
               pd.m_stageRadix.data(),
               pd.m_stageRemainder.data(),
               pd.m_stageRadix.size(),
               ws.plans.real_twiddles(ncfft / 2)};
  }
  return ws.plan;
}

const double* hann_window(std::size_t n) { return ws.hann_of(n).data(); }

BandStart band_start(std::size_t n, double dt, double min_hz) {
  const std::size_t m = padded_length(n);
  const double df = 1.0 / (static_cast<double>(m) * dt);
  const auto k_min = static_cast<std::size_t>(
      std::ceil(std::max(2.0 / (static_cast<double>(n) * dt), min_hz) / df));
  const std::size_t k0 = std::max<std::size_t>(k_min, 1);
  return {m, df, k_min, k0, m / 2 > k0 ? m / 2 - k0 : 0};
}

double smoothed_maximum(const double* band, std::size_t size) {
  const std::size_t w = std::min(kSmoothBins, size);
  double sum = 0.0, best_avg = 0.0;
  for (std::size_t i = 0; i < size; ++i) {
    sum += band[i];
    if (i >= w) sum -= band[i - w];
    if (i + 1 >= w) best_avg = std::max(best_avg, sum / static_cast<double>(w));
  }
  return best_avg;
}

double peak_frequency_hz(const std::complex<double>* bins, std::size_t n, double dt,
                         double min_hz) {
  const BandStart b = band_start(n, dt, min_hz);
  if (ws.scratch.capacity() < n) ws.scratch.reserve(n);  // the band: at most m/2 < n values
  // The first bin of largest |a_k| below Nyquist, from k_min (at least two periods in the record).
  // Each magnitude is computed once (std::abs of a complex: a hypot) and kept in `band`, which
  // clear_peak reorders: the peak's neighbours are read first.
  std::vector<double>& band = ws.scratch;  // reserved for the largest band: no allocation here
  band.clear();
  std::size_t best = 0;
  double best_mag = 0.0;
  for (std::size_t k = b.k0; k < b.m / 2; ++k) {
    const double a = std::abs(bins[k]);
    band.push_back(a);
    if (a > best_mag) best_mag = a, best = k;
  }
  return peak_of_band(b, band.data(), best, best_mag, smoothed_maximum(band.data(), band.size()));
}

double peak_of_band(const BandStart& b, double* band, std::size_t best, double best_mag,
                    double best_avg) {
  const auto [m, df, k_min, k0, size] = b;
  if (best == 0 || !(best_mag > 0.0) || !std::isfinite(best_mag)) return kNoPeak;
  const double mag_before = best > k0 ? band[best - 1 - k0] : 0.0;
  const double mag_after = best + 1 < m / 2 ? band[best + 1 - k0] : 0.0;
  if (!clear_peak(band, k0, m / 2, best, best_mag, best_avg)) return kNoPeak;
  // Parabolic interpolation of the log-magnitude (relative to the peak, so the result does not
  // depend on the signal's scale), only between considered bins.
  double shift = 0.0;
  if (best + 1 < m / 2 && best > k_min) {
    auto log_ratio = [&](double mag) { return std::log(std::max(mag / best_mag, 1e-300)); };
    const double l = log_ratio(mag_before), r = log_ratio(mag_after);
    const double den = l + r;  // l − 2c + r with c = log(1) = 0
    if (den < 0.0) shift = std::clamp(0.5 * (l - r) / den, -0.5, 0.5);
  }
  return (static_cast<double>(best) + shift) * df;
}

double* band_buffer(std::size_t count) {
  if (ws.lane_band.size() < count) ws.lane_band.resize(count);
  return ws.lane_band.data();
}

}  // namespace detail

double dominant_frequency_hz(const std::vector<double>& x, double dt, double min_hz) {
  const std::size_t n = x.size();
  if (n < 8) return kNoPeak;
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(n);
  const std::size_t m = detail::padded_length(n);
  const std::vector<double>& hann = ws.hann_of(n);
  ws.windowed.assign(m, 0.0);  // zero-padded to m
  for (std::size_t i = 0; i < n; ++i) ws.windowed[i] = (x[i] - mean) * hann[i];
  ws.fft.fwd(ws.bins, ws.windowed);  // bins 0 … m/2
  return detail::peak_frequency_hz(ws.bins.data(), n, dt, min_hz);
}

}  // namespace vsclab
