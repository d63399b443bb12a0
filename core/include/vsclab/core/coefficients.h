#pragma once
/// \file coefficients.h
/// The coefficients of a component with a lane path (a block's calc_t, fused_block.h; a law's
/// sample_t, lanes.h): the numbers its evaluation reads, one array with the same layout for one
/// case (T = double), for W lanes (T a SIMD batch) and on dual numbers (dual.h).
///
/// A component derives from LaneCoefficients<Names>, where Names holds the enumeration of its
/// coefficients, ending in kCoefficients. It computes them from its parameters in one static
/// function, `coefficients_of(const Params&)`, which refuses (ParamError) every parameter set its
/// constructor refuses, and which the constructor calls: so the registry can give the
/// coefficients of a parameter map without building the component (Registry's
/// Entry::coefficients, add_component), the same numbers the component evaluates with. It fills
/// them by name: each value with the enumerator it belongs to, every enumerator exactly once
/// (by_name), or the component does not compile. A brace list matched to the enumeration by
/// position, where a missing entry is silently zero, cannot be written this way.
/// \code
///   struct FirstOrderLagCoefficientNames {
///     enum : std::size_t { kGain, kInvTau, kCoefficients };
///   };
///   class FirstOrderLag final : public FusedBlock<FirstOrderLag, Filter>,
///                               public LaneCoefficients<FirstOrderLagCoefficientNames> {
///     ...  // calc_t reads c[kGain], c[kInvTau]: the enumerators are the class's names
///     static Coefficients<double> coefficients_of(const Params& p);
///   };
///   FirstOrderLag::Coefficients<double> FirstOrderLag::coefficients_of(const Params& p) {
///     Params::schema().validate(p);  // and any check of the constructor's own
///     return by_name(at<kGain>(p.gain), at<kInvTau>(1.0 / p.tau_s));
///   }
///   // in the constructor:
///   set_coefficients(coefficients_of(p_));
/// \endcode
/// A component whose number of coefficients is its own (a transfer function's, from its order)
/// derives from LaneCoefficientVector instead: its coefficients are a std::vector, laid out by
/// the component, and every lane of a pass has as many (the lanes share the block's sizes).

#include <array>
#include <cstddef>
#include <utility>
#include <vector>

namespace vsclab {

/// Whether C has a lane path: its `kLanes` (LaneCoefficients, LaneCoefficientVector below, or a
/// class's own), false without one.
template <class C>
constexpr bool has_lane_coefficients() {
  if constexpr (requires { C::kLanes; })
    return C::kLanes;
  else
    return false;
}

/// The value of the coefficient with index I.
template <std::size_t I>
struct CoefficientAt {
  double value;
};

template <std::size_t I>
constexpr CoefficientAt<I> at(double value) {
  return {value};
}

namespace detail {
/// Whether the indices are 0 … N−1, each once.
template <std::size_t N, std::size_t... I>
constexpr bool is_permutation_of_indices() {
  if (sizeof...(I) != N) return false;
  std::array<bool, N> seen{};
  for (const std::size_t i : {I...}) {
    if (i >= N || seen[i]) return false;
    seen[i] = true;
  }
  return true;
}
}  // namespace detail

/// The N coefficients, each from its at<I>(value).
template <std::size_t N, std::size_t... I>
constexpr std::array<double, N> make_coefficients(CoefficientAt<I>... c) {
  static_assert(sizeof...(I) == N, "make_coefficients<N>(): give every coefficient, each once");
  static_assert(detail::is_permutation_of_indices<N, I...>(),
                "make_coefficients<N>(): an index is repeated or out of range");
  std::array<double, N> out{};
  ((out[I] = c.value), ...);
  return out;
}

/// Coefficients of type C (std::array<U, N> or std::vector<U>) with as many as `like`, each
/// U(): what the lanes (gathered into batches) and the dual numbers fill.
template <class C, class Like>
C coefficients_like(const Like& like) {
  if constexpr (requires(C c) { c.resize(std::size_t{}); })
    return C(like.size());
  else
    return C{};
}

/// What makes a component's lane path, written once: `kLanes`, the `Coefficients<T>` array, the
/// one-case coefficients and their storage. `Names` is a struct with the unnamed enumeration of
/// the coefficients (its last enumerator kCoefficients, their count); deriving from it makes the
/// enumerators the component's own names.
template <class Names>
class LaneCoefficients : public Names {
 public:
  static constexpr bool kLanes = true;
  template <class T>
  using Coefficients = std::array<T, Names::kCoefficients>;
  /// The coefficients of this case, as the evaluation reads them.
  const Coefficients<double>& coefficients() const { return c_; }

 protected:
  LaneCoefficients() = default;
  /// The coefficients from every one by name, each once (make_coefficients): what
  /// `coefficients_of` returns.
  template <std::size_t... I>
  static Coefficients<double> by_name(CoefficientAt<I>... c) {
    return make_coefficients<Names::kCoefficients>(c...);
  }
  /// Call it in the constructor, with `coefficients_of(params)`.
  void set_coefficients(const Coefficients<double>& c) { c_ = c; }

 private:
  Coefficients<double> c_{};
};

/// The lane path of a component with a number of coefficients of its own: `kLanes`,
/// `Coefficients<T>` as a std::vector<T> (its layout the component's), the one-case
/// coefficients and their storage.
class LaneCoefficientVector {
 public:
  static constexpr bool kLanes = true;
  template <class T>
  using Coefficients = std::vector<T>;
  /// The coefficients of this case, as the evaluation reads them.
  const Coefficients<double>& coefficients() const { return c_; }

 protected:
  LaneCoefficientVector() = default;
  /// All of them, in the component's layout: call it in the constructor, with
  /// `coefficients_of(params)`.
  void set_coefficients(std::vector<double> c) { c_ = std::move(c); }

 private:
  Coefficients<double> c_;
};

}  // namespace vsclab
