#pragma once
/// \file lanes.h
/// Lanes: W cases of the same chain evaluated side by side, one SIMD lane per case (the
/// ensemble path, ensemble.h). This header has no SIMD types: a block's lane evaluation is
/// compiled per instruction set in its library's per-architecture units (core/src/lanes_*.cpp,
/// and those vsclab_lane_components generates in the build tree for the other libraries) and
/// reached through the small LaneBlock interface below.
///
/// Layout: a lane array of n values holds value i of lane l at [i * W + l] (structure of
/// arrays: the W lanes of one value are contiguous, one SIMD register).
///
/// A block author provides the lane path by writing its evaluation once as a template on the
/// scalar type (fused_block.h: `calc_t<T>` with T = double for one case, a SIMD batch for W
/// lanes) over its coefficients; blocks without it (plug-ins that write `calc`) run in the
/// scalar path.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <memory>
#include <span>
#include <type_traits>
#include <utility>

namespace vsclab {

class ContinuousBlock;
class Controller;

/// The instruction set of the lane path, chosen at run time.
enum class LaneArch {
  Scalar,  ///< no lane path: every case in the scalar path
  Avx2,    ///< 4 lanes of double (256-bit)
  Avx512,  ///< 8 lanes of double (512-bit)
};

/// Lanes per pass: 1, 4 or 8.
int lane_width(LaneArch arch);
/// "scalar", "avx2", "avx512".
const char* to_string(LaneArch arch);
/// The widest instruction set of this CPU that vsclab was built for; the environment variable
/// VSCLAB_LANES (scalar | avx2 | avx512) may ask for a narrower one (tests, benchmarks).
LaneArch best_lane_arch();

/// The evaluation of one block for W lanes: the same y = g(t, x, u) and ẋ = f(t, x, u) as the
/// block's evaluate(), lane by lane, to the bit (the same operations in the same order).
class LaneBlock {
 public:
  virtual ~LaneBlock() = default;
  /// x, u, y, dx: lane arrays of num_states, num_inputs, num_outputs, num_states values; y or
  /// dx null when not wanted.
  virtual void evaluate(double t, const double* x, const double* u, double* y,
                        double* dx) const = 0;
  /// A plant's metric signals (Plant::metric_signals) on the lanes: x and y lane arrays of its
  /// states and outputs, `out` a lane array of its `n` signals. False, with `out` untouched,
  /// when the block's type has no metric_signals_t (then each case computes its own).
  virtual bool metric_signals(double t, const double* x, const double* y, std::size_t n,
                              double* out) const = 0;
  /// A plant's scheduling signal i (Plant::scheduling_signal, what a gain schedule follows) at
  /// t into `out`, W values. False, with `out` untouched, when the block's type has no
  /// scheduling_signal_t.
  virtual bool scheduling_signal(std::size_t i, double t, double* out) const = 0;
};

/// The lane evaluation of `lanes` (W blocks of type B, B::kLanes) for `arch`: defined and
/// explicitly instantiated in the per-architecture unit of B's library.
template <class B, LaneArch Arch>
std::unique_ptr<const LaneBlock> make_lane_block(std::span<const B* const> lanes);

/// What a lane sample reads, as lane arrays: for a law on the sliding variable σ
/// (num_inputs values), for a law on the measurement the measurement and the reference
/// (num_inputs values each; the other pointers may be null); the values now of the law's
/// schedulable parameters (null when no lane has a schedule); the law's continuous states
/// (num_states values; null without); and the sample period, the same in every lane.
struct LaneSampleInputs {
  const double* sigma = nullptr;
  const double* measured = nullptr;
  const double* reference = nullptr;
  const double* gains = nullptr;
  const double* states = nullptr;
  double period_s = 0.0;
};

/// The sample of one law for W lanes (a law without continuous states, on the sliding variable
/// or on the measurement): the same command and memory update as its sample(), lane by lane, to
/// the bit. The ensemble samples the lanes' laws through it when every lane has one of that
/// type (Controller::make_lanes); otherwise each lane's law is sampled on its own.
class LaneController {
 public:
  virtual ~LaneController() = default;
  /// memory, u: lane arrays of memory_size and num_outputs values.
  virtual void sample(const LaneSampleInputs& in, double* memory, double* u) const = 0;
  /// Whether the law's continuous states have their derivatives on the lanes (its type writes
  /// derivatives_t); a law with states and without them has no lane sample.
  virtual bool integrates_states() const = 0;
  /// The derivatives dx of the law's continuous states x (lane arrays of num_states values)
  /// with the held measurement and reference of `in`, as Controller::derivatives gives them.
  virtual void derivatives(const LaneSampleInputs& in, const double* x, double* dx) const = 0;
};

/// What a law's sample_t<T> reads at a sample (T = double for one case, a batch for W lanes): σ
/// (num_inputs values) for a law on the sliding variable, the values now of its schedulable
/// parameters (null: its coefficients'), the sample period, for a law on the measurement the
/// measurement and the reference (num_inputs values each), and the law's continuous states
/// (num_states values). A law's derivatives_t<T> reads the held measurement and reference.
template <class T>
struct LawSample {
  const T* sigma;
  const T* gains;
  double period_s;
  const T* measured = nullptr;
  const T* reference = nullptr;
  const T* x = nullptr;
};

/// The lane sample of `lanes` (W laws of type C, C::kLanes) for `arch`: defined in
/// lane_batch.h and explicitly instantiated in the per-architecture unit of C's library.
template <class C, LaneArch Arch>
std::unique_ptr<const LaneController> make_lane_controller(std::span<const C* const> lanes);

/// The sliding variable of W surfaces of one type (Surface::make_lanes), side by side: σ from
/// the measurement and the references (lane arrays of the measured channels), one value per
/// lane, as each lane's Surface::evaluate gives it, to the bit.
class LaneSurface {
 public:
  virtual ~LaneSurface() = default;
  virtual void evaluate(const double* measured, const double* reference, double* sigma) const = 0;
};

/// The lane σ of `lanes` (W surfaces of type S, which read `measured` channels) for `arch`:
/// defined in lane_batch.h and explicitly instantiated in the per-architecture units of S's
/// library (vsclab_lane_components, SURFACES).
template <class S, LaneArch Arch>
std::unique_ptr<const LaneSurface> make_lane_surface(std::span<const S* const> lanes,
                                                     std::size_t measured);

/// r(t), ṙ(t) and r̈(t) of W sources of one type (Source::make_lanes), side by side, as each
/// lane's Source::evaluate gives them, to the bit.
class LaneSource {
 public:
  virtual ~LaneSource() = default;
  /// r(t) of every lane into `value` (W values), and ṙ(t) and r̈(t) into d1 and d2 where they
  /// are not null.
  virtual void evaluate(double t, double* value, double* d1, double* d2) const = 0;
};

/// The lane evaluation of `lanes` (W sources of type S, S::kLanes) for `arch`: defined in
/// lane_batch.h and explicitly instantiated in the per-architecture units of S's library
/// (vsclab_lane_components, SIGNAL_SOURCES).
template <class S, LaneArch Arch>
std::unique_ptr<const LaneSource> make_lane_source(std::span<const S* const> lanes);

namespace lane {

/// W of a scalar type: 1 for double, the batch's size for a SIMD batch of W doubles.
template <class T>
constexpr std::size_t width() {
  if constexpr (std::is_same_v<T, double>)
    return 1;
  else
    return T::size;
}

/// The type of a comparison on T: bool for double, a mask of W lanes for a batch.
template <class T>
using Mask = decltype(std::declval<const T&>() < std::declval<const T&>());

/// What a block's calc_t<T> needs beyond arithmetic, for T = double here; the per-architecture
/// units specialise it for their SIMD batches.
template <class T>
struct Ops;

template <>
struct Ops<double> {
  static double select(bool m, double a, double b) { return m ? a : b; }
  /// Lane l of a value or a mask, whether a mask has a lane set, and the W values at p.
  static double get(double v, std::size_t) { return v; }
  static bool get(bool m, std::size_t) { return m; }
  static bool any(bool m) { return m; }
  static double load(const double* p) { return *p; }
  static void store(double v, double* p) { *p = v; }
  /// sgn of sign.h: 1, −1, or 0 (for 0 and NaN).
  static double sgn(double v) { return static_cast<double>((v > 0.0) - (v < 0.0)); }
  /// Elementary functions: std's, per lane for a batch (the same bits), with their derivatives
  /// on dual numbers (dual.h).
  static double cos(double x) { return std::cos(x); }
  static double sin(double x) { return std::sin(x); }
  static double sqrt(double x) { return std::sqrt(x); }
  static double floor(double x) { return std::floor(x); }
  static double abs(double x) { return std::fabs(x); }
  /// −x, the sign bit flipped (−(+0) = −0). Write it for a negation in a lane template: xsimd's
  /// unary minus on an AVX-512 batch is 0 − x, which gives +0 for +0.
  static double neg(double x) { return -x; }
  /// f(x) for a function of one double: per lane for a batch. It has no derivative: a block
  /// that uses it has no exact Jacobians (dual.h).
  template <class F>
  static double map(double x, F&& f) {
    return f(x);
  }
};

/// std::clamp's operations on T, v < lo ? lo : (hi < v ? hi : v), as selects: the saturation of
/// the chain on one case and on W lanes, and a law's boundary layer.
template <class T>
T clamp(const T& v, const T& lo, const T& hi) {
  return Ops<T>::select(v < lo, lo, Ops<T>::select(hi < v, hi, v));
}
/// On one case, std::clamp itself (the same comparisons): GCC compiles it to a max and a min,
/// the selects above to a blend.
inline double clamp(double v, double lo, double hi) { return std::clamp(v, lo, hi); }

/// std::max(a, b) and std::min(a, b) on T: a < b ? b : a and b < a ? b : a (NaN in b gives a).
template <class T>
T max(const T& a, const T& b) {
  return Ops<T>::select(a < b, b, a);
}
template <class T>
T min(const T& a, const T& b) {
  return Ops<T>::select(b < a, b, a);
}
inline double max(double a, double b) { return std::max(a, b); }
inline double min(double a, double b) { return std::min(a, b); }

}  // namespace lane
}  // namespace vsclab
