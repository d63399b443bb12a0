#pragma once
/// \file lane_batch.h
/// The SIMD side of the lane path (lanes.h), for the per-architecture units only (a library's
/// lanes_avx2.cpp / lanes_avx512.cpp, compiled with that instruction set): the batch type of
/// each LaneArch (xsimd: 4 doubles on AVX2, 8 on AVX-512F), lane::Ops for batches, and the
/// LaneBlock of a block type B written with calc_t<T> (fused_block.h). Include it first in such
/// a unit, then the blocks' headers, then instantiate:
///   template std::unique_ptr<const LaneBlock> make_lane_block<Integrator, LaneArch::Avx2>(...);
///
/// Only IEEE-exact operations are used on the batches (+ − × ÷, comparisons, selects), and the
/// units are compiled without FMA contraction: a lane computes what the scalar path computes,
/// to the bit. Functions without an exact SIMD counterpart run per lane through Ops::map, once
/// for all lanes when their arguments are equal. cos and sin are computed on the batch with
/// the loaded libm's own operations and table, where a check at first use shows that this
/// gives std::cos's and std::sin's bits (lane::libm_cos, lane::libm_sin); otherwise they too
/// run per lane.

#include <immintrin.h>

#include <array>
#include <cstddef>
#include <memory>
#include <span>
#include <stdexcept>
#include <type_traits>
#include <xsimd/xsimd.hpp>

#include "vsclab/core/coefficients.h"
#include "vsclab/core/controller.h"
#include "vsclab/core/lanes.h"
#include "vsclab/core/source.h"

namespace vsclab {

template <LaneArch Arch>
struct LaneBatch;
template <>
struct LaneBatch<LaneArch::Avx2> {
  using type = xsimd::batch<double, xsimd::avx2>;
};
template <>
struct LaneBatch<LaneArch::Avx512> {
  using type = xsimd::batch<double, xsimd::avx512f>;
};

namespace lane {

/// y = std::cos(x) on each lane, to the bit, computed on the batch with the operations of the
/// loaded libm's cos (core/src/lane_cos.h), and true; false, with y untouched, where that is not
/// verified (another libm or CPU, or VSCLAB_LANE_COS=std): then call std::cos per lane. For
/// xsimd::avx2 and xsimd::avx512f, instantiated in vsclab_core's lane_cos_avx2.cpp and
/// lane_cos_avx512.cpp.
template <class A>
bool libm_cos(const xsimd::batch<double, A>& x, xsimd::batch<double, A>& y);
/// The same for std::sin (glibc's `__sin` in its FMA variant, on the same table).
template <class A>
bool libm_sin(const xsimd::batch<double, A>& x, xsimd::batch<double, A>& y);

template <class A>
struct Ops<xsimd::batch<double, A>> {
  using B = xsimd::batch<double, A>;
  using M = xsimd::batch_bool<double, A>;
  static B select(const M& m, const B& a, const B& b) { return xsimd::select(m, a, b); }
  static double get(const B& v, std::size_t l) {
    alignas(A::alignment()) std::array<double, B::size> a;
    v.store_aligned(a.data());
    return a[l];
  }
  static bool get(const M& m, std::size_t l) { return get(select(m, B(1.0), B(0.0)), l) != 0.0; }
  static bool any(const M& m) { return xsimd::any(m); }
  static B load(const double* p) { return B::load_unaligned(p); }
  static void store(const B& v, double* p) { v.store_unaligned(p); }
  // std's functions lane by lane, so that a lane gives the bits of the scalar path. cos and
  // sin: once when the lanes' arguments are equal (cheaper than the batch), else as the batch
  // with libm's own operations where they are verified (libm_cos, libm_sin), else lane by lane.
  static B cos(const B& x) {
    return libm_or_map(
        x, [](const B& v, B& y) { return libm_cos(v, y); }, [](double a) { return std::cos(a); });
  }
  static B sin(const B& x) {
    return libm_or_map(
        x, [](const B& v, B& y) { return libm_sin(v, y); }, [](double a) { return std::sin(a); });
  }
  /// Correctly rounded, as std::sqrt. On AVX-512 the masked form with every lane set: GCC 12
  /// warns of the plain form's undefined pass-through operand (avx512fintrin.h).
  static B sqrt(const B& x) {
    if constexpr (std::is_same_v<typename B::arch_type, xsimd::avx512f>)
      return B(_mm512_mask_sqrt_pd(x, static_cast<__mmask8>(0xFF), x));
    else
      return xsimd::sqrt(x);
  }
  /// Exact, as std::floor; on AVX-512 the masked form, as sqrt.
  static B floor(const B& x) {
    if constexpr (std::is_same_v<typename B::arch_type, xsimd::avx512f>)
      return B(_mm512_mask_roundscale_pd(x, static_cast<__mmask8>(0xFF), x, _MM_FROUND_TO_NEG_INF));
    else
      return xsimd::floor(x);
  }
  static B abs(const B& x) { return xsimd::abs(x); }  // the sign bit cleared, as std::fabs
  /// The sign bit flipped, as −x on a double (xsimd's unary minus is 0 − x on AVX-512F).
  static B neg(const B& x) { return xsimd::bitwise_xor(x, B(-0.0)); }
  /// sgn of sign.h on each lane: 1, −1, or 0 (for 0 and NaN).
  static B sgn(const B& v) {
    const B zero(0.0);
    return xsimd::select(v > zero, B(1.0), xsimd::select(v < zero, B(-1.0), zero));
  }
  template <class F>
  static B map(const B& x, F&& f) {
    alignas(B::arch_type::alignment()) std::array<double, B::size> v;
    x.store_aligned(v.data());
    if (uniform(v)) return B(f(v[0]));
    for (auto& e : v) e = f(e);
    return B::load_aligned(v.data());
  }
  /// f's value once when the lanes' arguments are equal, else libm's batch function where it is
  /// verified (it returns true), else f lane by lane.
  template <class Libm, class F>
  static B libm_or_map(const B& x, Libm libm, F f) {
    alignas(A::alignment()) std::array<double, B::size> v;
    x.store_aligned(v.data());
    if (uniform(v)) return B(f(v[0]));
    if constexpr (std::is_same_v<A, xsimd::avx2> || std::is_same_v<A, xsimd::avx512f>) {
      B y;
      if (libm(x, y)) return y;
    }
    for (auto& e : v) e = f(e);
    return B::load_aligned(v.data());
  }
  /// Whether the W values are equal (false when the first is NaN).
  static bool uniform(const std::array<double, B::size>& v) {
    bool same = true;
    for (std::size_t l = 1; l < B::size; ++l) same &= v[l] == v[0];
    return same;
  }
};

}  // namespace lane

/// The coefficients of Batch::size components of one type K (a block or a law, K::kLanes), lane
/// l from lanes[l]: coefficient i in batch i. The one check of the lane count of the lane
/// evaluations below (it runs first among their members' initialisers that read every lane).
template <class Batch, class K>
typename K::template Coefficients<Batch> gather_coefficients(std::span<const K* const> lanes) {
  if (lanes.size() != Batch::size) throw std::logic_error("gather_coefficients: wrong lane count");
  auto c = coefficients_like<typename K::template Coefficients<Batch>>(lanes[0]->coefficients());
  for (const K* k : lanes)
    if (k->coefficients().size() != c.size())
      throw std::logic_error("gather_coefficients: lanes with other numbers of coefficients");
  for (std::size_t i = 0; i < c.size(); ++i) {
    alignas(Batch::arch_type::alignment()) std::array<double, Batch::size> v;
    for (std::size_t l = 0; l < Batch::size; ++l) v[l] = lanes[l]->coefficients()[i];
    c[i] = Batch::load_aligned(v.data());
  }
  return c;
}

/// The lanes of a block type B (B::kLanes): the coefficients of every lane gathered into
/// batches at construction; evaluate() loads the lane arrays into batches, runs B::calc_t on
/// them and stores the results.
template <class B, class Batch>
class LaneBlockImpl final : public LaneBlock {
 public:
  static constexpr std::size_t kMaxSignals = 16;
  explicit LaneBlockImpl(std::span<const B* const> lanes)
      : ns_(n(lanes[0]->num_states())),
        ni_(n(lanes[0]->num_inputs())),
        no_(n(lanes[0]->num_outputs())),
        c_(gather_coefficients<Batch>(lanes)) {
    if (ns_ > kMaxSignals || ni_ > kMaxSignals || no_ > kMaxSignals)
      throw std::logic_error("LaneBlockImpl: too many signals");
    if constexpr (kDeclaresSizes)
      if (ns_ != B::kStates || ni_ != B::kInputs || no_ != B::kOutputs)
        throw std::logic_error("LaneBlockImpl: sizes other than the type declares");
  }

  void evaluate(double t, const double* x, const double* u, double* y, double* dx) const override {
    // A block type that declares its sizes (kStates, kInputs, kOutputs: the plants), and a block
    // of one input and one output with one or two states (a filter, an actuator), has its sizes
    // known to the compiler, which then keeps its batches in registers.
    if constexpr (kDeclaresSizes) {
      evaluate_n<B::kStates, B::kInputs, B::kOutputs>(t, x, u, y, dx);
    } else {
      if (ni_ == 1 && no_ == 1 && ns_ == 1) return evaluate_n<1, 1, 1>(t, x, u, y, dx);
      if (ni_ == 1 && no_ == 1 && ns_ == 2) return evaluate_n<2, 1, 1>(t, x, u, y, dx);
      evaluate_n<kMaxSignals, kMaxSignals, kMaxSignals>(t, x, u, y, dx);
    }
  }

  bool metric_signals(double t, const double* x, const double* y, std::size_t n,
                      double* out) const override {
    if constexpr (requires(const Batch* p, Batch* o) { B::metric_signals_t(c_, t, p, p, o); }) {
      constexpr std::size_t W = Batch::size;
      if (n > kMaxSignals) throw std::logic_error("LaneBlockImpl: too many metric signals");
      std::array<Batch, kMaxSignals> xb, yb, ob;
      for (std::size_t i = 0; i < ns_; ++i) xb[i] = Batch::load_unaligned(x + i * W);
      for (std::size_t i = 0; i < no_; ++i) yb[i] = Batch::load_unaligned(y + i * W);
      B::metric_signals_t(c_, t, xb.data(), yb.data(), ob.data());
      for (std::size_t i = 0; i < n; ++i) ob[i].store_unaligned(out + i * W);
      return true;
    } else {
      return false;
    }
  }

  bool scheduling_signal(std::size_t i, double t, double* out) const override {
    if constexpr (requires { B::scheduling_signal_t(c_, i, t); }) {
      B::scheduling_signal_t(c_, i, t).store_unaligned(out);
      return true;
    } else {
      return false;
    }
  }

 private:
  /// The evaluation with NS states, NI inputs and NO outputs known to the compiler, or
  /// (kMaxSignals) the block's sizes read at run time.
  template <std::size_t NS, std::size_t NI, std::size_t NO>
  void evaluate_n(double t, const double* x, const double* u, double* y, double* dx) const {
    constexpr std::size_t W = Batch::size;
    const std::size_t ns = NS < kMaxSignals ? NS : ns_, ni = NI < kMaxSignals ? NI : ni_,
                      no = NO < kMaxSignals ? NO : no_;
    std::array<Batch, kMaxSignals> xb, ub, yb, db;
    if constexpr (NS < kMaxSignals) {  // (a block of other sizes compiles this path too)
      xb.fill(Batch(0.0));
      ub.fill(Batch(0.0));
    }
    for (std::size_t i = 0; i < ns; ++i) xb[i] = Batch::load_unaligned(x + i * W);
    for (std::size_t i = 0; i < ni; ++i) ub[i] = Batch::load_unaligned(u + i * W);
    B::calc_t(c_, t, xb.data(), ub.data(), y ? yb.data() : nullptr, dx ? db.data() : nullptr);
    if (y)
      for (std::size_t i = 0; i < no; ++i) yb[i].store_unaligned(y + i * W);
    if (dx)
      for (std::size_t i = 0; i < ns; ++i) db[i].store_unaligned(dx + i * W);
  }
  static std::size_t n(int v) { return static_cast<std::size_t>(v); }
  /// Whether B declares its sizes (each below kMaxSignals).
  static constexpr bool declares_sizes() {
    if constexpr (requires { B::kStates + B::kInputs + B::kOutputs; })
      return B::kStates < kMaxSignals && B::kInputs < kMaxSignals && B::kOutputs < kMaxSignals;
    else
      return false;
  }
  static constexpr bool kDeclaresSizes = declares_sizes();
  std::size_t ns_, ni_, no_;
  typename B::template Coefficients<Batch> c_;
};

template <class B, LaneArch Arch>
std::unique_ptr<const LaneBlock> make_lane_block(std::span<const B* const> lanes) {
  return std::make_unique<LaneBlockImpl<B, typename LaneBatch<Arch>::type>>(lanes);
}

/// The lanes of a law type C (C::kLanes): its coefficients gathered into batches at
/// construction; sample() loads the lane arrays, runs C::sample_t on them and stores the
/// command and the memory.
template <class C, class Batch>
class LaneControllerImpl final : public LaneController {
 public:
  static constexpr std::size_t kMaxSignals = 16;
  explicit LaneControllerImpl(std::span<const C* const> lanes)
      : on_measurement_(lanes[0]->input() == ControllerInput::Measurement),
        ni_(n(lanes[0]->num_inputs())),
        nm_(n(lanes[0]->memory_size())),
        ns_(n(lanes[0]->num_states())),
        no_(n(lanes[0]->num_outputs())),
        ng_(lanes[0]->schedulable_parameters().size()),
        c_(gather_coefficients<Batch>(lanes)) {
    if (ni_ > kMaxSignals || nm_ > kMaxSignals || no_ > kMaxSignals || ng_ > kMaxSignals ||
        ns_ > kMaxSignals)
      throw std::logic_error("LaneControllerImpl: too many signals");
  }

  void sample(const LaneSampleInputs& in, double* memory, double* u) const override {
    constexpr std::size_t W = Batch::size;
    std::array<Batch, kMaxSignals> sb, yb, rb, xb, mb, gb, ub;
    for (std::size_t i = 0; i < ni_; ++i) {
      if (on_measurement_) {
        yb[i] = Batch::load_unaligned(in.measured + i * W);
        rb[i] = Batch::load_unaligned(in.reference + i * W);
      } else {
        sb[i] = Batch::load_unaligned(in.sigma + i * W);
      }
    }
    for (std::size_t i = 0; i < ns_; ++i) xb[i] = Batch::load_unaligned(in.states + i * W);
    for (std::size_t i = 0; i < nm_; ++i) mb[i] = Batch::load_unaligned(memory + i * W);
    if (in.gains)
      for (std::size_t i = 0; i < ng_; ++i) gb[i] = Batch::load_unaligned(in.gains + i * W);
    const LawSample<Batch> s{on_measurement_ ? nullptr : sb.data(),
                             in.gains ? gb.data() : nullptr,
                             in.period_s,
                             on_measurement_ ? yb.data() : nullptr,
                             on_measurement_ ? rb.data() : nullptr,
                             ns_ > 0 ? xb.data() : nullptr};
    C::sample_t(c_, s, mb.data(), ub.data());
    for (std::size_t i = 0; i < nm_; ++i) mb[i].store_unaligned(memory + i * W);
    for (std::size_t i = 0; i < no_; ++i) ub[i].store_unaligned(u + i * W);
  }

  /// The law type's derivatives_t, when it has one.
  static constexpr bool kIntegrates =
      requires(const typename C::template Coefficients<Batch>& c, const LawSample<Batch>& s,
               const Batch* x, Batch* dx) {
    C::derivatives_t(c, s, x, dx);
  };
  bool integrates_states() const override { return kIntegrates; }
  void derivatives(const LaneSampleInputs& in, const double* x, double* dx) const override {
    if constexpr (kIntegrates) {
      constexpr std::size_t W = Batch::size;
      std::array<Batch, kMaxSignals> yb, rb, xb, db;
      for (std::size_t i = 0; i < ni_; ++i) {
        yb[i] = Batch::load_unaligned(in.measured + i * W);
        rb[i] = Batch::load_unaligned(in.reference + i * W);
      }
      for (std::size_t i = 0; i < ns_; ++i) xb[i] = Batch::load_unaligned(x + i * W);
      const LawSample<Batch> s{nullptr, nullptr, in.period_s, yb.data(), rb.data(), xb.data()};
      C::derivatives_t(c_, s, xb.data(), db.data());
      for (std::size_t i = 0; i < ns_; ++i) db[i].store_unaligned(dx + i * W);
    } else {
      throw std::logic_error("LaneControllerImpl: the law has no derivatives on the lanes");
    }
  }

 private:
  static std::size_t n(int v) { return static_cast<std::size_t>(v); }
  bool on_measurement_;  ///< a law on the measurement (and the reference), not on σ
  std::size_t ni_, nm_, ns_, no_, ng_;
  typename C::template Coefficients<Batch> c_;
};

template <class C, LaneArch Arch>
std::unique_ptr<const LaneController> make_lane_controller(std::span<const C* const> lanes) {
  return std::make_unique<LaneControllerImpl<C, typename LaneBatch<Arch>::type>>(lanes);
}

/// The lanes of a surface type S (S::kLanes): its coefficients gathered into batches, its
/// choices (an error surface's channel) the first lane's, which the others share
/// (Surface::make_lanes checks it); evaluate() loads the measured channels and the references,
/// runs the first lane's S::sigma_t on the batches and stores σ.
template <class S, class Batch>
class LaneSurfaceImpl final : public LaneSurface {
 public:
  static constexpr std::size_t kMaxSignals = 16;
  LaneSurfaceImpl(std::span<const S* const> lanes, std::size_t measured)
      : first_(lanes[0]), n_(measured), c_(gather_coefficients<Batch>(lanes)) {
    if (n_ > kMaxSignals) throw std::logic_error("LaneSurfaceImpl: too many channels");
  }
  void evaluate(const double* measured, const double* reference, double* sigma) const override {
    constexpr std::size_t W = Batch::size;
    std::array<Batch, kMaxSignals> yb, rb;
    for (std::size_t i = 0; i < n_; ++i) {
      yb[i] = Batch::load_unaligned(measured + i * W);
      rb[i] = Batch::load_unaligned(reference + i * W);
    }
    Batch s;
    first_->sigma_t(c_, yb.data(), rb.data(), &s);
    s.store_unaligned(sigma);
  }

 private:
  const S* first_;
  std::size_t n_;
  typename S::template Coefficients<Batch> c_;
};

template <class S, LaneArch Arch>
std::unique_ptr<const LaneSurface> make_lane_surface(std::span<const S* const> lanes,
                                                     std::size_t measured) {
  return std::make_unique<LaneSurfaceImpl<S, typename LaneBatch<Arch>::type>>(lanes, measured);
}

/// The lanes of a source type S (S::kLanes): its coefficients gathered into batches;
/// evaluate() runs S::value_t on them at t and stores r, ṙ and r̈.
template <class S, class Batch>
class LaneSourceImpl final : public LaneSource {
 public:
  explicit LaneSourceImpl(std::span<const S* const> lanes)
      : c_(gather_coefficients<Batch>(lanes)) {}
  void evaluate(double t, double* value, double* d1, double* d2) const override {
    const BasicSourceValue<Batch> v = S::value_t(c_, t);
    v.value.store_unaligned(value);
    if (d1) v.d1.store_unaligned(d1);
    if (d2) v.d2.store_unaligned(d2);
  }

 private:
  typename S::template Coefficients<Batch> c_;
};

template <class S, LaneArch Arch>
std::unique_ptr<const LaneSource> make_lane_source(std::span<const S* const> lanes) {
  return std::make_unique<LaneSourceImpl<S, typename LaneBatch<Arch>::type>>(lanes);
}

}  // namespace vsclab
