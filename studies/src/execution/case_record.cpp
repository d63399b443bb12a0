#include "vsclab/studies/case_record.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "vsclab/studies/sweep_random.h"

namespace vsclab {
namespace {

using json = nlohmann::ordered_json;

json num(double v) {
  if (std::isfinite(v)) return v;
  return std::isnan(v) ? "nan" : v > 0 ? "inf" : "-inf";
}

double get_num(const json& j) {
  if (j.is_number()) return j.get<double>();
  const std::string s = j.get<std::string>();
  if (s == "inf") return std::numeric_limits<double>::infinity();
  if (s == "-inf") return -std::numeric_limits<double>::infinity();
  if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
  throw std::runtime_error("not a number: " + s);
}

json nums(const std::vector<double>& v) {
  json a = json::array();
  for (double x : v) a.push_back(num(x));
  return a;
}

std::vector<double> get_nums(const json& j) {
  std::vector<double> v;
  for (const auto& x : j) v.push_back(get_num(x));
  return v;
}

}  // namespace

std::string format_case_record(const CaseRecord& r) {
  const RunResult& res = r.result;
  const Metrics& m = res.metrics;
  json metrics = json::object();
  for (const auto& info : metric_infos()) metrics[info.name] = num(m.*info.member);
  json plant_metrics = json::object();  // in the plant's order (ordered_json keeps it)
  for (std::size_t k = 0; k < m.plant_names.size() && k < m.plant_values.size(); ++k)
    plant_metrics[m.plant_names[k]] = num(m.plant_values[k]);
  json ex = json::array();
  for (const auto& e : m.exceedances)
    ex.push_back(json::array({num(e.t_start_s), num(e.t_end_s), num(e.t_peak_s),
                              num(e.peak_abs_error), nums(e.aux_at_peak)}));
  json profile = json::array();
  for (const auto& p : m.profile)
    profile.push_back(json::array({num(p.t_start_s), num(p.t_end_s), num(p.t_peak_s),
                                   num(p.max_abs_error), num(p.rms_error), nums(p.aux_at_peak)}));
  json series = json::object();
  for (const auto& [name, pts] : r.series) {
    json a = json::array();
    for (const auto& [t, v] : pts) a.push_back(json::array({num(t), num(v)}));
    series[name] = std::move(a);
  }
  const json j = {{"index", r.index},
                  {"run", r.run},
                  {"fingerprint", r.fingerprint},
                  {"wall_time_s", num(r.wall_time_s)},
                  {"ok", res.ok},
                  {"reason", res.reason},
                  {"t_stop_s", num(res.t_stop_s)},
                  {"steps", res.steps},
                  {"metrics", metrics},
                  {"plant_metrics", plant_metrics},
                  {"aux_names", m.aux_names},
                  {"aux_at_max", nums(m.aux_at_max)},
                  {"exceedances", ex},
                  {"profile", profile},
                  {"series", series}};
  return j.dump() + "\n";
}

std::optional<CaseRecord> parse_case_record(const std::string& line) {
  try {
    const json j = json::parse(line);
    CaseRecord r;
    r.index = j.at("index").get<std::size_t>();
    r.run = j.at("run").get<std::string>();
    r.fingerprint = j.at("fingerprint").get<std::string>();
    r.wall_time_s = get_num(j.at("wall_time_s"));
    RunResult& res = r.result;
    res.ok = j.at("ok").get<bool>();
    res.reason = j.at("reason").get<std::string>();
    res.t_stop_s = get_num(j.at("t_stop_s"));
    res.steps = j.at("steps").get<std::int64_t>();
    Metrics& m = res.metrics;
    const json& metrics = j.at("metrics");
    for (const auto& info : metric_infos()) m.*info.member = get_num(metrics.at(info.name));
    for (const auto& [name, value] : j.at("plant_metrics").items()) {
      m.plant_names.push_back(name);
      m.plant_values.push_back(get_num(value));
    }
    m.aux_names = j.at("aux_names").get<std::vector<std::string>>();
    m.aux_at_max = get_nums(j.at("aux_at_max"));
    for (const auto& e : j.at("exceedances"))
      m.exceedances.push_back({get_num(e.at(0)), get_num(e.at(1)), get_num(e.at(2)),
                               get_num(e.at(3)), get_nums(e.at(4))});
    for (const auto& p : j.at("profile"))
      m.profile.push_back({get_num(p.at(0)), get_num(p.at(1)), get_num(p.at(2)), get_num(p.at(3)),
                           get_num(p.at(4)), get_nums(p.at(5))});
    for (const auto& [name, pts] : j.at("series").items()) {
      auto& s = r.series[name];
      s.reserve(pts.size());
      for (const auto& pt : pts) s.emplace_back(get_num(pt.at(0)), get_num(pt.at(1)));
    }
    return r;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

std::string fingerprint_of(const std::string& text) {
  return fmt::format("{:016x}", stable_hash(text));
}

}  // namespace vsclab
