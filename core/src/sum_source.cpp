#include "vsclab/core/sources/sum_source.h"

#include <algorithm>
#include <array>
#include <string>

#include "vsclab/core/catalog.h"

namespace vsclab {
namespace {

// The order of the sum, the smallest of its terms' (checked before the base is built from it).
int smallest_order(const std::vector<std::shared_ptr<const Source>>& terms) {
  if (terms.empty())
    throw ConfigError(std::string(SumSource::kName) + ": a sum needs at least one term");
  int order = 2;
  for (std::size_t i = 0; i < terms.size(); ++i) {
    if (!terms[i])
      throw ConfigError(std::string(SumSource::kName) + ": term " + std::to_string(i) +
                        " is empty (no source)");
    order = std::min(order, terms[i]->derivative_order());
  }
  return order;
}

}  // namespace

SumSource::SumSource(std::vector<std::shared_ptr<const Source>> terms)
    : Source(kName, smallest_order(terms)), terms_(std::move(terms)) {}

SourceValue SumSource::do_evaluate(double t) const {
  SourceValue sum;
  for (const auto& term : terms_) {
    const SourceValue v = term->evaluate(t);
    sum.value += v.value, sum.d1 += v.d1, sum.d2 += v.d2;
  }
  // A derivative beyond the order is "not given" (source.h): 0, not a partial sum of the terms
  // that happen to give it.
  if (derivative_order() < 2) sum.d2 = 0.0;
  if (derivative_order() < 1) sum.d1 = 0.0;
  return sum;
}

namespace {

/// W sums side by side: each term's lane evaluation, added lane by lane in the order of
/// SumSource::do_evaluate (from 0.0, term after term), the derivatives beyond the order 0.
class LaneSum final : public LaneSource {
 public:
  static constexpr std::size_t kMaxLanes = 16;
  LaneSum(std::vector<std::unique_ptr<const LaneSource>> terms, std::size_t lanes, int order)
      : terms_(std::move(terms)), w_(lanes), order_(order) {}
  void evaluate(double t, double* value, double* d1, double* d2) const override {
    std::array<double, kMaxLanes> v, v1, v2;
    std::fill(value, value + w_, 0.0);
    if (d1) std::fill(d1, d1 + w_, 0.0);
    if (d2) std::fill(d2, d2 + w_, 0.0);
    for (const auto& term : terms_) {
      term->evaluate(t, v.data(), d1 ? v1.data() : nullptr, d2 ? v2.data() : nullptr);
      for (std::size_t l = 0; l < w_; ++l) {
        value[l] += v[l];
        if (d1) d1[l] += v1[l];
        if (d2) d2[l] += v2[l];
      }
    }
    if (d2 && order_ < 2) std::fill(d2, d2 + w_, 0.0);
    if (d1 && order_ < 1) std::fill(d1, d1 + w_, 0.0);
  }

 private:
  std::vector<std::unique_ptr<const LaneSource>> terms_;
  std::size_t w_;
  int order_;
};

}  // namespace

std::unique_ptr<const LaneSource> SumSource::do_make_lanes(std::span<const Source* const> lanes,
                                                           LaneArch arch) const {
  std::vector<const SumSource*> sums;
  for (const Source* s : lanes) {
    const auto* sum = dynamic_cast<const SumSource*>(s);
    if (!sum || sum->terms_.size() != terms_.size() ||
        sum->derivative_order() != derivative_order())
      return nullptr;
    sums.push_back(sum);
  }
  if (lanes.size() > LaneSum::kMaxLanes) return nullptr;
  std::vector<std::unique_ptr<const LaneSource>> terms;
  for (std::size_t i = 0; i < terms_.size(); ++i) {
    std::vector<const Source*> term;
    for (const SumSource* sum : sums) term.push_back(sum->terms_[i].get());
    terms.push_back(term[0]->make_lanes(term, arch));
    if (!terms.back()) return nullptr;
  }
  return std::make_unique<LaneSum>(std::move(terms), lanes.size(), derivative_order());
}

namespace builtin {
void register_sum_source(Catalog& c) {
  // A hand-made entry: a sum is built from its terms (by the study loader), not from parameters.
  Registry<Source>::Entry e;
  e.name = SumSource::kName;
  e.description = "sum of the sources in terms = [...] (a study table)";
  e.composite = true;
  e.factory = [](const ParamMap&) -> std::unique_ptr<const Source> {
    throw ConfigError("sum: give its terms = [{ type = ... }, ...]; a sum is built from its terms");
  };
  c.sources.add(std::move(e));
}
}  // namespace builtin
}  // namespace vsclab
