#include "vsclab/core/sources/table_source.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <optional>
#include <string_view>

#include "vsclab/core/catalog.h"

namespace vsclab {
namespace {

bool strictly_increasing(const std::vector<double>& xs) {
  return std::adjacent_find(xs.begin(), xs.end(), std::greater_equal<>()) == xs.end();
}

std::string_view trim(std::string_view s) {
  constexpr std::string_view kSpace = " \t\r\n";
  const std::size_t first = s.find_first_not_of(kSpace);
  if (first == std::string_view::npos) return {};
  return s.substr(first, s.find_last_not_of(kSpace) - first + 1);
}

// A finite number spelled out in full ("1.5", "+2", "-3e-4"), or nothing.
std::optional<double> parse_number(std::string_view field) {
  field = trim(field);
  // from_chars takes no '+' sign; drop one, so that "+-1" still fails.
  if (field.starts_with('+')) field.remove_prefix(1);
  if (field.starts_with('+')) return std::nullopt;
  double d = 0.0;
  const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), d);
  if (field.empty() || ec != std::errc() || end != field.data() + field.size() || !std::isfinite(d))
    return std::nullopt;
  return d;
}

// The points of a CSV file, read line by line; every problem names the file and the line.
class TableFileReader {
 public:
  explicit TableFileReader(const std::string& path) : path_(path) {}

  void read(std::vector<double>& times, std::vector<double>& values) const {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path_, ec))
      fail(std::filesystem::exists(path_, ec) ? "must be a CSV file: it is not a regular file"
                                              : "must be a CSV file: no such file");
    std::ifstream in(path_);
    if (!in) fail("must be a CSV file: it cannot be opened for reading");
    std::string line;
    bool first = true;
    for (std::size_t number = 1; std::getline(in, line); ++number) {
      std::string_view text = line;
      if (number == 1 && text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);  // UTF-8 BOM
      if (trim(text).empty()) continue;
      const bool header = first && !parse_number(text.substr(0, text.find(',')));
      first = false;
      if (!header) add_point(number, text, times, values);
    }
    if (times.size() < 2)
      fail(fmt::format("must hold at least 2 points (t, value); it has {}", times.size()));
  }

 private:
  void add_point(std::size_t number, std::string_view text, std::vector<double>& times,
                 std::vector<double>& values) const {
    const std::size_t comma = text.find(',');
    if (comma == std::string_view::npos || text.find(',', comma + 1) != std::string_view::npos)
      fail_at(number, text, "expected two comma-separated columns t, value");
    const auto t = parse_number(text.substr(0, comma));
    const auto v = parse_number(text.substr(comma + 1));
    if (!t || !v)
      fail_at(number, text, fmt::format("the {} is not a finite number", !t ? "time" : "value"));
    if (!times.empty() && *t <= times.back())
      fail_at(
          number, text,
          fmt::format("times must be strictly increasing (t = {} after t = {})", *t, times.back()));
    times.push_back(*t);
    values.push_back(*v);
  }
  [[noreturn]] void fail_at(std::size_t number, std::string_view text,
                            const std::string& why) const {
    fail(fmt::format("must be a CSV file of points t, value: line {} \"{}\": {}", number,
                     trim(text), why));
  }
  [[noreturn]] void fail(const std::string& why) const {
    throw ParamError(TableSource::kName, "file", to_string(ParamValue(path_)), why);
  }

  std::string path_;
};

}  // namespace

const ParamSchema<TableSourceParams>& TableSourceParams::schema() {
  using P = TableSourceParams;
  constexpr auto kAny = std::numeric_limits<std::size_t>::max();
  static const auto s =
      ParamSchema<P>(TableSource::kName)
          .reals("times_s", &P::times_s, "s", Range::any(), 0, kAny,
                 "times of the inline points, strictly increasing")
          .reals("values", &P::values, "signal unit", Range::any(), 0, kAny,
                 "values of the inline points, one per time")
          .path("file", &P::file,
                "CSV file of the points: two columns t, value; a header line allowed")
          .rule(
              "exactly one of: the points inline (times_s and values) or a CSV file (file)",
              {"file", "times_s", "values"},
              [](const P& p) { return p.file.empty() != (p.times_s.empty() && p.values.empty()); })
          .rule("values has one entry per time in times_s", {"values", "times_s"},
                [](const P& p) { return p.values.size() == p.times_s.size(); })
          .rule("times_s has at least 2 points when they are inline", {"times_s"},
                [](const P& p) { return !p.file.empty() || p.times_s.size() >= 2; })
          .rule("times_s strictly increasing", {"times_s"},
                [](const P& p) { return strictly_increasing(p.times_s); });
  return s;
}

TableSource::TableSource(const Params& p) : Source(kName, 1), p_(p) {
  Params::schema().validate(p_);
  if (p_.file.empty()) {
    times_s_ = p_.times_s, values_ = p_.values;
  } else {
    TableFileReader(p_.file).read(times_s_, values_);
  }
}

SourceValue TableSource::do_evaluate(double t) const {
  // `!(t >= ...)` holds a NaN time too, which must not index past the points below.
  if (!(t >= times_s_.front())) return {values_.front(), 0.0, 0.0};
  if (t >= times_s_.back()) return {values_.back(), 0.0, 0.0};
  // The piece i with t_i <= t < t_{i+1}: upper_bound finds t_{i+1}, the first time after t.
  const auto next = std::upper_bound(times_s_.begin(), times_s_.end(), t);
  const auto i = static_cast<std::size_t>(next - times_s_.begin()) - 1;
  const double slope = (values_[i + 1] - values_[i]) / (times_s_[i + 1] - times_s_[i]);
  return {values_[i] + slope * (t - times_s_[i]), slope, 0.0};
}

namespace builtin {
void register_table_source(Catalog& c) {
  // No default: a table needs its points.
  add_component<TableSource>(c.sources,
                             "piecewise-linear through points (times_s, values) or a CSV file, "
                             "ends held",
                             Defaults::None);
}
}  // namespace builtin
}  // namespace vsclab
