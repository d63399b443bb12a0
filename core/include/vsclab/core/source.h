#pragma once
/// \file source.h
/// A signal source: a function of time r(t), with its first and second time derivatives where
/// they exist in closed form. Sources give the reference of each measured channel and the
/// disturbances injected at the plant input and output (closed_loop.h). A source is immutable
/// and its evaluation is a pure `const` function of t: noise sources are counter-based, so a
/// source has no hidden state and a run is reproducible alone.
///
/// Registered like every component (catalog.h: `Catalog::sources`) with a parameter schema;
/// `vsclab describe sine` lists the parameters.

#include <string>

namespace vsclab {

/// r(t), ṙ(t) and r̈(t). Derivatives beyond Source::derivative_order() are 0 (not given).
struct SourceValue {
  double value = 0.0;
  double d1 = 0.0;  ///< ṙ [unit/s]
  double d2 = 0.0;  ///< r̈ [unit/s²]
};

class Source {
 public:
  Source(const Source&) = delete;
  Source& operator=(const Source&) = delete;
  virtual ~Source();

  const std::string& type_name() const { return type_name_; }
  /// How many time derivatives evaluate() gives in closed form: 0 (the value only), 1 (ṙ) or
  /// 2 (ṙ and r̈). Piecewise sources (step, square, a table) count the derivative almost
  /// everywhere: 0 on the pieces, the jumps left out.
  int derivative_order() const { return derivative_order_; }
  /// r, ṙ and r̈ at t (s).
  SourceValue evaluate(double t) const { return do_evaluate(t); }

 protected:
  Source(std::string type_name, int derivative_order);

 private:
  virtual SourceValue do_evaluate(double t) const = 0;
  std::string type_name_;
  int derivative_order_;
};

}  // namespace vsclab
