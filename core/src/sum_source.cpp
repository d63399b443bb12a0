#include "vsclab/core/sources/sum_source.h"

#include <algorithm>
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
