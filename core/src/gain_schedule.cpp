#include "vsclab/core/gain_schedule.h"

#include <fmt/format.h>

#include <cmath>

#include "schedule_value.h"
#include "vsclab/core/plant.h"

namespace vsclab {

std::optional<int> schedule_signal(const Plant& plant, std::string_view signal) {
  if (signal == kScheduleOnTime) return kScheduleTime;
  if (signal == kScheduleOnReference) return kScheduleReference;
  const std::vector<PlantOutput> own = plant.scheduling_signals();
  for (std::size_t i = 0; i < own.size(); ++i)
    if (own[i].name == signal) return static_cast<int>(i);
  return std::nullopt;
}

double schedule_signal_value(const Plant& plant, int index, double t, double reference) {
  if (index == kScheduleTime) return t;
  if (index == kScheduleReference) return reference;
  return plant.scheduling_signal(static_cast<std::size_t>(index), t);
}

double GainSchedule::at(double s) const {
  return detail::schedule_value(
      knots.size(), [this](std::size_t i) { return knots[i]; },
      [this](std::size_t i) { return values[i]; }, s);
}

std::string GainSchedule::problem() const {
  if (knots.size() < 2)
    return fmt::format("has {} knot(s); a schedule needs at least two", knots.size());
  if (values.size() != knots.size())
    return fmt::format("has {} knots and {} values; give one value per knot", knots.size(),
                       values.size());
  for (std::size_t i = 0; i < knots.size(); ++i) {
    if (!std::isfinite(knots[i])) return fmt::format("knot {} is {}", i + 1, knots[i]);
    if (!std::isfinite(values[i])) return fmt::format("value {} is {}", i + 1, values[i]);
    if (i > 0 && !(knots[i] > knots[i - 1]))
      return fmt::format("knots must be strictly increasing: knot {} = {} follows knot {} = {}",
                         i + 1, knots[i], i, knots[i - 1]);
  }
  return "";
}

}  // namespace vsclab
