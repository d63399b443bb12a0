#pragma once
/// \file lane_cos.h
/// (internal) cos on a SIMD batch with the operations of this process's libm, so that a lane
/// gets the bits std::cos gives the scalar path (lane_batch.h, lane::Ops::cos), without leaving
/// the batch: for the units of one instruction set (lane_cos_avx2.cpp, lane_cos_avx512.cpp),
/// compiled with FMA instructions and without FMA contraction.
///
/// The scalar path's std::cos is glibc's `__cos` (sysdeps/ieee754/dbl-64/s_sin.c), in the
/// variant glibc's ifunc picks on a CPU with AVX2 and FMA (`__cos_fma`, that source compiled with
/// FMA contraction). What follows is its arithmetic, operation for operation, as the
/// disassembly of Debian 12's libm.so.6 (glibc 2.36) shows it, each product-sum written as the
/// fused operation it was compiled to:
///
///   |x| < 2^-27                  1
///   |x| < 0.855469               do_cos(x, 0)
///   |x| < 2.426265               do_sin(a, da), a + da = π/2 − |x| (two-part π/2)
///   |x| < 105414350              x − n π/2 = b + db (π/2 in four parts), then ±do_cos or
///                                ±do_sin(b, db) by n mod 4
///   otherwise (and NaN, ±inf)    std::cos itself, lane by lane
///
/// do_cos and do_sin round |x| to the nearest i/128 with `big` (1.5 · 2^45), take sin and cos of
/// i/128 as two doubles each from libm's own table (libm_sincos_table(), read from the loaded
/// libm itself), and correct them by short Taylor polynomials of the remainder. Whether this
/// reproduces the loaded libm is not assumed: verified_libm_cos_table<A>() compares it with
/// std::cos on every path before the first use, and without a table or on one difference the
/// lanes keep calling std::cos per lane.

#include <immintrin.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <xsimd/xsimd.hpp>

#include "libm_sincos_table.h"
#include "vsclab/core/lane_batch.h"

namespace vsclab::detail {

/// The fused operations of libm's FMA variant on an instruction set's batch.
template <class A>
struct FusedOps;

#if defined(__AVX2__) && defined(__FMA__)
template <>
struct FusedOps<xsimd::avx2> {
  using B = xsimd::batch<double, xsimd::avx2>;
  static B fma(const B& a, const B& b, const B& c) { return _mm256_fmadd_pd(a, b, c); }
  static B fnma(const B& a, const B& b, const B& c) { return _mm256_fnmadd_pd(a, b, c); }
  static B fms(const B& a, const B& b, const B& c) { return _mm256_fmsub_pd(a, b, c); }
};
#endif

#if defined(__AVX512F__)
template <>
struct FusedOps<xsimd::avx512f> {
  using B = xsimd::batch<double, xsimd::avx512f>;
  static B fma(const B& a, const B& b, const B& c) { return _mm512_fmadd_pd(a, b, c); }  // ab + c
  static B fnma(const B& a, const B& b, const B& c) {  // −ab + c
    return _mm512_fnmadd_pd(a, b, c);
  }
  static B fms(const B& a, const B& b, const B& c) { return _mm512_fmsub_pd(a, b, c); }  // ab − c
};
#endif

template <class A>
class LibmCos {
 public:
  using B = xsimd::batch<double, A>;
  using F = FusedOps<A>;
  static constexpr std::size_t W = B::size;

  explicit LibmCos(const double* table) : t_(table) {}

  B operator()(const B& x) const {
    const B ax = xsimd::abs(x);
    const auto tiny = ax < word(0x3e400000);  // the bounds on the high word of |x|, as doubles
    const auto near = ax < word(0x3feb6000);
    const auto mid = ax < word(0x400368fd);
    const auto reduced = ax < word(0x419921fb);  // false for NaN
    const auto p1 = near & ~tiny, p2 = mid & ~near, p3 = reduced & ~mid;
    B r(1.0);
    if (xsimd::any(p1)) r = xsimd::select(p1, sin_or_cos(on(p1, x, 0.0), B(0.0), every(true)), r);
    if (xsimd::any(p2)) r = xsimd::select(p2, around_half_pi(on(p2, x, 1.0)), r);
    if (xsimd::any(p3)) r = xsimd::select(p3, reduce(on(p3, x, 0.0), true), r);
    if (!xsimd::all(reduced)) r = per_lane(x, r, reduced, [](double v) { return std::cos(v); });
    return r;
  }

  /// sin x, glibc's `__sin` on the same pieces: x itself below 2^-26, do_sin(x, 0) below
  /// 0.855469, ±do_cos(π/2 − |x|) below 2.426265 (the sign of x), and after the reduction
  /// x − n π/2 = b + db do_sin or do_cos(b, db) by n mod 4, negated for n mod 4 in {2, 3}.
  B sin(const B& x) const {
    const B ax = xsimd::abs(x);
    const auto tiny = ax < word(0x3e500000);
    const auto near = ax < word(0x3feb6000);
    const auto mid = ax < word(0x400368fd);
    const auto reduced = ax < word(0x419921fb);  // false for NaN
    const auto p1 = near & ~tiny, p2 = mid & ~near, p3 = reduced & ~mid;
    B r = x;
    if (xsimd::any(p1)) r = xsimd::select(p1, sin_or_cos(on(p1, x, 0.0), B(0.0), every(false)), r);
    if (xsimd::any(p2)) {
      const B x2 = on(p2, x, 1.0);
      const B t = bits(0x3ff921fb54442d18) - xsimd::abs(x2);
      r = xsimd::select(p2, copysign(sin_or_cos(t, bits(0x3c91a62633145c07), every(true)), x2), r);
    }
    if (xsimd::any(p3)) r = xsimd::select(p3, reduce(on(p3, x, 0.0), false), r);
    if (!xsimd::all(reduced)) r = per_lane(x, r, reduced, [](double v) { return std::sin(v); });
    return r;
  }

 private:
  /// The double whose high word is `high` and low word 0.
  static B word(std::uint32_t high) {
    return B(std::bit_cast<double>(static_cast<std::uint64_t>(high) << 32));
  }
  static B bits(std::uint64_t u) { return B(std::bit_cast<double>(u)); }
  static xsimd::batch_bool<double, A> every(bool v) { return xsimd::batch_bool<double, A>(v); }
  /// x where m, elsewhere a value of the same path (`other`), so that every lane of a path's
  /// arithmetic stays inside the table.
  static B on(const xsimd::batch_bool<double, A>& m, const B& x, double other) {
    return xsimd::select(m, x, B(other));
  }
  static B neg(const B& v) { return -v; }
  static B copysign(const B& v, const B& s) {
    const B sign(-0.0);
    return xsimd::bitwise_or(xsimd::abs(v), xsimd::bitwise_and(s, sign));
  }

  /// sin(i/128), its correction, cos(i/128), its correction, for the i in the low word of u.
  struct Entry {
    B sn, ssn, cs, ccs;
  };
  Entry lookup(const B& u) const {
    alignas(A::alignment()) std::array<double, W> us, a, b, c, d;
    u.store_aligned(us.data());
    for (std::size_t l = 0; l < W; ++l) {
      const std::size_t k =
          static_cast<std::size_t>(static_cast<std::uint32_t>(std::bit_cast<std::uint64_t>(us[l])))
          << 2;
      a[l] = t_[k];
      b[l] = t_[k + 1];
      c[l] = t_[k + 2];
      d[l] = t_[k + 3];
    }
    return {B::load_aligned(a.data()), B::load_aligned(b.data()), B::load_aligned(c.data()),
            B::load_aligned(d.data())};
  }

  static B sin_poly(const B& xx) {
    return F::fma(xx, bits(0x3f811110e829872f), bits(0xbfc5555555555515));
  }
  static B cos_poly(const B& xx) {
    return F::fma(xx, F::fma(xx, bits(0x3f56c16bedd9e239), bits(0xbfa5555555555535)), B(0.5));
  }

  static B big() { return bits(0x42c8000000000000); }

  /// do_cos(x, dx) from u = |x| + big and its table entry.
  static B cos_part(const B& x, const B& dx, const B& u, const Entry& e) {
    const B d = xsimd::select(x < B(0.0), neg(dx), dx);
    const B xr = (xsimd::abs(x) - (u - big())) + d;
    const B xx = xr * xr;
    const B s = F::fma(xr * xx, sin_poly(xx), xr);
    const B c = xx * cos_poly(xx);
    const B cor = F::fnma(s, e.sn, F::fnma(c, e.cs, F::fnma(s, e.ssn, e.ccs)));
    return e.cs + cor;
  }

  /// do_sin(x, dx) for |x| ≥ 0.126, from u = |x| + big and its table entry.
  static B sin_part(const B& x, const B& dx, const B& u, const Entry& e) {
    const B d = xsimd::select(x <= B(0.0), neg(dx), dx);
    const B xr = xsimd::abs(x) - (u - big());
    const B xx = xr * xr;
    const B s = xr + F::fma(xr * xx, sin_poly(xx), d);
    const B c = F::fma(xr, d, xx * cos_poly(xx));
    const B cor = F::fma(s, e.cs, F::fnma(c, e.sn, F::fma(s, e.ccs, e.ssn)));
    return copysign(e.sn + cor, x);
  }

  /// do_sin(x, dx) for |x| < 0.126: its Taylor polynomial.
  static B sin_taylor(const B& x, const B& dx) {
    const B xx = x * x;
    B p = F::fma(bits(0xbe5addffc2fcdf59), xx, bits(0x3ec71de27b9a7ed9));
    p = F::fma(p, xx, bits(0xbf2a01a019db08b8));
    p = F::fma(p, xx, bits(0x3f81111111110ece));
    p = F::fma(p, xx, bits(0xbfc5555555555555));
    return x + F::fma(xx, F::fms(p, x, dx * B(0.5)), dx);
  }

  /// do_cos (where `cos_lanes`) or do_sin (elsewhere) of x + dx, |x| below π/4 or so: one table
  /// lookup for both (they round |x| to i/128 alike).
  B sin_or_cos(const B& x, const B& dx, const xsimd::batch_bool<double, A>& cos_lanes) const {
    const B u = xsimd::abs(x) + big();
    const Entry e = lookup(u);
    const auto taylor = ~cos_lanes & (xsimd::abs(x) < bits(0x3fc020c49ba5e354));  // 0.126
    B r = xsimd::all(cos_lanes) ? cos_part(x, dx, u, e)
          : xsimd::none(cos_lanes)
              ? sin_part(x, dx, u, e)
              : xsimd::select(cos_lanes, cos_part(x, dx, u, e), sin_part(x, dx, u, e));
    if (xsimd::any(taylor)) r = xsimd::select(taylor, sin_taylor(x, dx), r);
    return r;
  }

  /// 0.855469 ≤ |x| < 2.426265: sin(π/2 − |x|).
  B around_half_pi(const B& x) const {
    const B hp1 = bits(0x3c91a62633145c07);
    const B y = bits(0x3ff921fb54442d18) - xsimd::abs(x);
    const B a = y + hp1;
    const B da = (y - a) + hp1;
    return sin_or_cos(a, da, every(false));  // do_sin
  }

  /// 2.426265 ≤ |x| < 105414350: x = n π/2 + b + db, cos x (`cosine`) or sin x = ±cos or
  /// ±sin(b + db).
  B reduce(const B& x, bool cosine) const {
    const B toint = bits(0x4338000000000000);
    const B t = F::fma(x, bits(0x3fe45f306dc9c883), toint);
    const B xn = t - toint;
    const B y = F::fnma(xn, bits(0xbe4dde973c000000), F::fnma(xn, bits(0x3ff921fb58000000), x));
    const B pp3 = bits(0xbc8cb3b398000000), pp4 = bits(0xbacd747f23e32ed7);
    const B t2 = F::fnma(xn, pp3, y);
    B db = F::fnma(xn, pp3, y - t2);
    const B b = F::fnma(xn, pp4, t2);
    db = db + F::fnma(xn, pp4, t2 - b);
    // n mod 4, the low bits of t: t less t rounded to a multiple of 4 (1.5 · 2^54 added and
    // taken away, exactly), r in {−2, −1, 0, 1, 2} with n ≡ r (mod 4).
    const B four = bits(0x4358000000000000);
    const B r4 = t - ((t + four) - four);
    const auto two = xsimd::abs(r4) == B(2.0);
    const auto even = (r4 == B(0.0)) | two;
    // cos: do_sincos(b, db, n + 1): do_cos where (n + 1) & 1 (n even), negated where
    // (n + 1) & 2 (n mod 4 is 1 or 2); sin: do_sincos(b, db, n), do_cos where n is odd,
    // negated where n & 2 (n mod 4 is 2 or 3, r4 is 2, −2 or −1).
    const auto cos_lanes = cosine ? even : ~even;
    const auto negate = cosine ? (r4 == B(1.0)) | two : (r4 == B(-1.0)) | two;
    const B r = sin_or_cos(b, db, cos_lanes);
    return xsimd::select(negate, neg(r), r);
  }

  /// f (std::cos or std::sin) on the lanes outside `done`.
  template <class F>
  static B per_lane(const B& x, const B& r, const xsimd::batch_bool<double, A>& done, F f) {
    alignas(A::alignment()) std::array<double, W> xs, rs, ds;
    x.store_aligned(xs.data());
    r.store_aligned(rs.data());
    xsimd::select(done, B(1.0), B(0.0)).store_aligned(ds.data());
    for (std::size_t l = 0; l < W; ++l)
      if (ds[l] == 0.0) rs[l] = f(xs[l]);
    return B::load_aligned(rs.data());
  }

  const double* t_;
};

/// Whether `lanes` (the batch function under test) gives `scalar`'s bits on a sample of every
/// path of libm's function, both sides of its bounds `bound` and of the table's entries. A fixed
/// sample: the same check every run.
template <class A, class Lanes, class Scalar>
bool gives_libm_bits(const Lanes& lanes, const Scalar& scalar, const std::array<double, 4>& bound) {
  using B = xsimd::batch<double, A>;
  constexpr std::size_t W = B::size;
  std::uint64_t state = 0x9e3779b97f4a7c15ULL;
  auto next = [&state] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return state >> 11;
  };
  alignas(A::alignment()) std::array<double, W> xs, ys;
  for (int i = 0; i < 40000; ++i) {
    for (std::size_t l = 0; l < W; ++l) {
      const double u = static_cast<double>(next()) * 0x1p-53;  // [0, 1)
      double x;
      if (i % 4 == 0) {  // near a bound
        x = bound[next() % 4] * (1.0 + (u - 0.5) * 1e-6);
      } else if (i % 4 == 1) {  // on and near the table's points
        x = static_cast<double>(next() % 110) / 128.0 + (u - 0.5) * 1e-9;
      } else {  // log-uniform from 1e-10 to 1e9
        x = std::pow(10.0, -10.0 + 19.0 * u);
      }
      xs[l] = (next() & 1) ? -x : x;
    }
    lanes(B::load_aligned(xs.data())).store_aligned(ys.data());
    for (std::size_t l = 0; l < W; ++l)
      if (std::bit_cast<std::uint64_t>(ys[l]) != std::bit_cast<std::uint64_t>(scalar(xs[l])))
        return false;
  }
  return true;
}

/// libm's table if LibmCos<A> gives std::cos's bits (gives_libm_bits), nullptr otherwise. Run
/// once.
template <class A>
const double* verified_libm_cos_table() {
  const double* table = libm_sincos_table();
  if (!table) return nullptr;
  const LibmCos<A> f(table);
  const bool same =
      gives_libm_bits<A>([&f](const auto& x) { return f(x); }, [](double x) { return std::cos(x); },
                         {std::ldexp(1.0, -27), 0.85546875, 2.426265, 105414350.0});
  return same ? table : nullptr;
}

/// libm's table if LibmCos<A>::sin gives std::sin's bits, nullptr otherwise. Run once.
template <class A>
const double* verified_libm_sin_table() {
  const double* table = libm_sincos_table();
  if (!table) return nullptr;
  const LibmCos<A> f(table);
  const bool same = gives_libm_bits<A>([&f](const auto& x) { return f.sin(x); },
                                       [](double x) { return std::sin(x); },
                                       {std::ldexp(1.0, -26), 0.85546875, 2.426265, 105414350.0});
  return same ? table : nullptr;
}

}  // namespace vsclab::detail

namespace vsclab {

/// lane::libm_cos (lane_batch.h) for the batches of A: the table is found and checked at the
/// first call. Instantiated in lane_cos_avx2.cpp and lane_cos_avx512.cpp.
template <class A>
bool lane::libm_cos(const xsimd::batch<double, A>& x, xsimd::batch<double, A>& y) {
  static const double* const table = detail::verified_libm_cos_table<A>();
  if (!table) return false;
  y = detail::LibmCos<A>(table)(x);
  return true;
}

/// lane::libm_sin (lane_batch.h) for the batches of A: as libm_cos, with its own check.
template <class A>
bool lane::libm_sin(const xsimd::batch<double, A>& x, xsimd::batch<double, A>& y) {
  static const double* const table = detail::verified_libm_sin_table<A>();
  if (!table) return false;
  y = detail::LibmCos<A>(table).sin(x);
  return true;
}

namespace detail {
/// y[i] = f(x[i]) for n values, W at a time, through f = lane::libm_cos or lane::libm_sin of A;
/// false, with y untouched, where f is not verified.
template <class B, class F>
bool lane_values(F f, const double* x, double* y, std::size_t n) {
  constexpr std::size_t W = B::size;
  B out;
  if (!f(B(0.0), out)) return false;
  alignas(B::arch_type::alignment()) std::array<double, W> in, res;
  for (std::size_t i = 0; i < n; i += W) {
    const std::size_t m = n - i < W ? n - i : W;
    for (std::size_t l = 0; l < W; ++l) in[l] = l < m ? x[i + l] : 0.0;
    f(B::load_aligned(in.data()), out);
    out.store_aligned(res.data());
    for (std::size_t l = 0; l < m; ++l) y[i + l] = res[l];
  }
  return true;
}
}  // namespace detail

/// detail::lane_cos_values and lane_sin_values (libm_sincos_table.h).
template <LaneArch Arch>
bool detail::lane_cos_values(const double* x, double* y, std::size_t n) {
  using B = typename LaneBatch<Arch>::type;
  return lane_values<B>([](const B& v, B& out) { return lane::libm_cos(v, out); }, x, y, n);
}
template <LaneArch Arch>
bool detail::lane_sin_values(const double* x, double* y, std::size_t n) {
  using B = typename LaneBatch<Arch>::type;
  return lane_values<B>([](const B& v, B& out) { return lane::libm_sin(v, out); }, x, y, n);
}

}  // namespace vsclab
