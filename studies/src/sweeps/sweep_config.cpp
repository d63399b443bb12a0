#include "sweeps/sweep_config.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "study/toml_reader.h"
#include "vsclab/core/error.h"
#include "vsclab/studies/sweep_random.h"

namespace vsclab::loader {
namespace {

/// A number of a sweep table (integer or float), or an error naming where it is.
double sweep_number(const Layer& root, const toml::node& n, const std::string& ctx,
                    const std::string& what) {
  if (auto i = n.as_integer()) return static_cast<double>(i->get());
  if (auto d = n.as_floating_point(); d && std::isfinite(d->get())) return d->get();
  throw ConfigError(fmt::format("{}: {}: {} = {} must be a finite number", root.where(n), ctx, what,
                                node_text(n)));
}

/// The parameters of distribution `p.dist` given as `dv`: a relative spread, or two numbers.
void read_distribution(const Layer& root, const toml::node& dv, const std::string& kctx,
                       RandomParam& p) {
  const std::string& d = p.dist;
  const std::string loc = root.where(dv);
  if (d == "uniform_rel" || d == "normal_rel") {
    p.a = sweep_number(root, dv, kctx, d);
    const double hi = d == "uniform_rel" ? 1.0 : 0.5;
    if (!(p.a >= 0.0 && p.a < hi))
      throw ConfigError(
          fmt::format("{}: {}: {} = {} must be in [0, {}) (a relative spread: 0.2 = ±20 %)", loc,
                      kctx, d, node_text(dv), hi));
    return;
  }
  const toml::array* a = dv.as_array();
  if (!a || a->size() != 2)
    throw ConfigError(fmt::format("{}: {}: {} = {} must be a list of two numbers, {}", loc, kctx, d,
                                  node_text(dv),
                                  d == "normal" ? "[mean, standard deviation]" : "[low, high]"));
  p.a = sweep_number(root, (*a)[0], kctx, d + "[0]");
  p.b = sweep_number(root, (*a)[1], kctx, d + "[1]");
  if (d == "normal" && !(p.b >= 0.0))
    throw ConfigError(fmt::format("{}: {}: normal = {}: the standard deviation must be >= 0", loc,
                                  kctx, node_text(dv)));
  if (d != "normal" && !(p.a <= p.b))
    throw ConfigError(
        fmt::format("{}: {}: {} = {}: low must be <= high", loc, kctx, d, node_text(dv)));
  if (d == "integers" && ((*a)[0].as_integer() == nullptr || (*a)[1].as_integer() == nullptr))
    throw ConfigError(fmt::format("{}: {}: integers = {} must be two integers [low, high]", loc,
                                  kctx, node_text(dv)));
}

/// min and max of a random key: only for a normal draw, min < max, and a range that can be
/// drawn (normal_rel's depends on the base run's value: checked with the cases).
void check_truncation(const Layer& root, const toml::node& v, const std::string& kctx,
                      const RandomParam& p) {
  if (!p.truncated()) return;
  const toml::node* at = v.as_table()->get(v.as_table()->contains("min") ? "min" : "max");
  if (p.dist != "normal" && p.dist != "normal_rel")
    throw ConfigError(fmt::format(
        "{}: {}: min and max truncate a normal draw (normal, normal_rel); {} is bounded by its "
        "own parameters",
        root.where(*at), kctx, p.dist));
  if (!(p.min < p.max))
    throw ConfigError(
        fmt::format("{}: {}: min = {} must be < max = {}", root.where(*at), kctx, p.min, p.max));
  if (const std::string why = truncation_problem(p); !why.empty())
    throw ConfigError(fmt::format("{}: {}: the truncated normal cannot be drawn: {}",
                                  root.where(*at), kctx, why));
}

/// One entry `"<key>" = { <dist> = ..., group = "...", min = ..., max = ... }` of a sweep's
/// random table.
RandomParam read_random_key(const Layer& root, std::string key, const toml::node& v,
                            const std::string& ctx) {
  RandomParam p;
  p.key = std::move(key);
  const std::string kctx = fmt::format("{}: random.\"{}\"", ctx, p.key);
  const auto& dists = random_distribution_names();
  if (!v.is_table())
    throw ConfigError(
        fmt::format("{}: {} must be a table such as {{ uniform_rel = 0.2 }} (distributions: {})",
                    root.where(v), kctx, join(dists)));
  std::vector<std::string> allowed = dists;
  allowed.insert(allowed.end(), {"group", "min", "max"});
  check_keys(root, *v.as_table(), kctx, allowed);
  for (auto&& [dk, dv] : *v.as_table()) {
    const std::string d(dk.str());
    if (d == "min" || d == "max") {
      (d == "min" ? p.min : p.max) = sweep_number(root, dv, kctx, d);
      continue;
    }
    if (d == "group") {
      if (!dv.is_string() || dv.as_string()->get().empty())
        throw ConfigError(fmt::format("{}: {}: group = {} must be a non-empty string",
                                      root.where(dv), kctx, node_text(dv)));
      p.group = dv.as_string()->get();
      continue;
    }
    if (!p.dist.empty())
      throw ConfigError(fmt::format("{}: {}: two distributions ({} and {}); give one",
                                    root.where(dk.source()), kctx, p.dist, d));
    p.dist = d;
    read_distribution(root, dv, kctx, p);
  }
  if (p.dist.empty())
    throw ConfigError(
        fmt::format("{}: {}: no distribution; give one of: {}", root.where(v), kctx, join(dists)));
  check_truncation(root, v, kctx, p);
  return p;
}

/// random = { "<key>" = { <dist> = ..., group = "..." }, ... } of a [[sweep]].
std::vector<RandomParam> read_random(const Layer& root, const toml::node& r,
                                     const std::string& ctx) {
  if (!r.is_table() || r.as_table()->empty())
    throw ConfigError(
        fmt::format("{}: {}: random must be a table of key = {{ distribution }}, e.g. "
                    "random = {{ \"plant.kc0_N_per_m\" = {{ uniform_rel = 0.2 }} }}",
                    root.where(r), ctx));
  std::vector<RandomParam> out;
  for (auto&& [k, v] : *r.as_table())
    out.push_back(read_random_key(root, std::string(k.str()), v, ctx));
  return out;
}

/// base = "<run>" or bases = ["<run>", ...]: runs of the file, each once.
void read_bases(const StudyFile& file, const toml::table& t, const TableReader& get,
                SweepConfig& sc) {
  const std::string& ctx = get.context();
  if (t.get("base") && t.get("bases"))
    throw ConfigError(fmt::format("{}: {}: give base (one run) or bases (a list of runs), not both",
                                  get.loc(nullptr), ctx));
  const toml::node* bases = t.get("bases");
  if (bases) {
    sc.bases = get.strs("bases", true);
    if (sc.bases.empty())
      throw ConfigError(fmt::format("{}: {}: bases must be a non-empty list of [[run]] names",
                                    get.loc(bases), ctx));
  } else {
    sc.bases = {get.str("base", true)};
  }
  const std::string loc = get.loc(bases ? bases : t.get("base"));
  const std::vector<std::string>& runs = file.file_runs();
  std::set<std::string> seen;
  for (const auto& b : sc.bases) {
    if (std::find(runs.begin(), runs.end(), b) == runs.end())
      throw ConfigError(
          fmt::format("{}: {}: {} = \"{}\" is not a [[run]] of this study{}; runs: {}", loc, ctx,
                      bases ? "bases" : "base", b, did_you_mean(b, runs), join(runs)));
    if (!seen.insert(b).second)
      throw ConfigError(fmt::format("{}: {}: bases lists \"{}\" twice", loc, ctx, b));
  }
  sc.base = sc.bases.front();
}

/// grid = { "<key>" = [values], ... }: the keys in the TOML library's (alphabetical) order.
void read_grid(const Layer& root, const toml::node& g, const std::string& ctx, SweepTable& s) {
  if (!g.is_table() || g.as_table()->empty())
    throw ConfigError(
        fmt::format("{}: {}: grid must be a table of key = [values], e.g. grid = "
                    "{{ \"controller.V\" = [1000, 3000] }}",
                    root.where(g), ctx));
  for (auto&& [k, v] : *g.as_table()) {
    const std::string key(k.str());
    s.config.keys.push_back(key);
    if (!v.is_array() || v.as_array()->empty())
      throw ConfigError(fmt::format("{}: {}: grid.\"{}\" = {} must be a non-empty list of values",
                                    root.where(v), ctx, key, node_text(v)));
    s.grid.emplace_back();
    s.shown.emplace_back();
    for (const auto& e : *v.as_array()) {
      if (e.is_table() || e.is_array())
        throw ConfigError(
            fmt::format("{}: {}: grid.\"{}\" values must be numbers, strings or booleans",
                        root.where(v), ctx, key));
      s.grid.back().push_back(&e);
      s.shown.back().push_back(to_string(to_param(e, root.where(e), ctx, key)));
    }
  }
}

/// random = {...} and draws = N.
void read_draws(const Layer& root, const toml::table& t, const toml::node* rnd,
                const std::string& ctx, SweepConfig& sc) {
  const toml::node* d = t.get("draws");
  if (!rnd) {
    if (d)
      throw ConfigError(fmt::format("{}: {}: draws = {} needs a random table of the keys to draw",
                                    root.where(*d), ctx, node_text(*d)));
    return;
  }
  sc.random = read_random(root, *rnd, ctx);
  for (const auto& p : sc.random) {
    if (std::find(sc.keys.begin(), sc.keys.end(), p.key) != sc.keys.end())
      throw ConfigError(fmt::format("{}: {}: \"{}\" is both a grid key and a random key",
                                    root.where(*rnd), ctx, p.key));
    sc.keys.push_back(p.key);
  }
  if (!d || !d->as_integer() || d->as_integer()->get() < 1 || d->as_integer()->get() > 100000)
    throw ConfigError(
        fmt::format("{}: {}: draws = {} must be an integer in [1, 100000] (the "
                    "random draws per base run and grid point){}",
                    d ? root.where(*d) : root.where(t), ctx, d ? node_text(*d) : "(missing)",
                    d ? integer_note(*d) : ""));
  sc.draws = d->as_integer()->get();
}

/// The name, bases, flags and metrics of a sweep.
void read_header(const StudyFile& file, const toml::table& t, SweepConfig& sc) {
  const Layer& root = file.root();
  const TableReader get(root, t, fmt::format("sweep \"{}\"", sc.name));
  const std::string& ctx = get.context();
  read_bases(file, t, get, sc);
  sc.select = get.str("select", false);
  sc.allow_failures = get.flag("allow_failures", sc.allow_failures);
  sc.signals = get.flag("signals", sc.signals);
  sc.common_random_numbers = get.flag("common_random_numbers", sc.common_random_numbers);
  sc.streams = get.str("streams", false, sc.name);  // stream_name()
  if (!safe_file_name(sc.streams))
    throw ConfigError(fmt::format(
        "{}: {}: streams = \"{}\" must be a sweep-like name: non-empty, without '/', '\\', '.' "
        "or spaces",
        get.loc(get.node("streams")), ctx, sc.streams));
  sc.stats = get.strs("stats", false);
  if (const toml::node* sd = t.get("seed")) {
    if (!sd->as_integer() || sd->as_integer()->get() < 0)
      throw ConfigError(fmt::format(
          "{}: {}: seed = {} must be an integer >= 0 (the root of this sweep's random draws){}",
          root.where(*sd), ctx, node_text(*sd), integer_note(*sd)));
    sc.seed = static_cast<std::uint64_t>(sd->as_integer()->get());
    sc.own_seed = true;
  }
}

}  // namespace

SweepTable read_sweep_table(const StudyFile& file, const toml::table& t) {
  const Layer& root = file.root();
  check_keys(root, t, "[[sweep]]",
             {"name", "base", "bases", "grid", "random", "draws", "common_random_numbers",
              "streams", "signals", "select", "stats", "allow_failures", "seed"});
  SweepTable s;
  SweepConfig& sc = s.config;
  sc.name = TableReader(root, t, "[[sweep]]").file_name("name", "it names the sweep's files");
  s.location = root.where(t);
  read_header(file, t, sc);
  const std::string ctx = fmt::format("sweep \"{}\"", sc.name);
  const toml::node* g = t.get("grid");
  const toml::node* rnd = t.get("random");
  if (!g && !rnd)
    throw ConfigError(fmt::format(
        "{}: {}: a sweep needs a grid (grid = {{ \"controller.V\" = [1000, 3000] }}) and/or "
        "random draws (random = {{ ... }} with draws = N)",
        s.location, ctx));
  if (g) read_grid(root, *g, ctx, s);
  sc.grid_keys = sc.keys.size();
  read_draws(root, t, rnd, ctx, sc);
  s.grid_location = g ? root.where(*g) : "";
  s.random_location = rnd ? root.where(*rnd) : "";
  std::size_t grid_cases = 1;
  for (const auto& v : s.grid) grid_cases *= v.size();
  s.draws = static_cast<std::size_t>(std::max<std::int64_t>(sc.draws, 1));
  s.per_base = grid_cases * s.draws;
  s.cases = s.per_base * sc.bases.size();
  if (s.per_base > 100000 || s.cases > 100000)
    throw ConfigError(fmt::format("{}: {}: {} cases is more than 100000", s.location, ctx,
                                  s.per_base > 100000 ? s.per_base : s.cases));
  return s;
}

void check_sweep_metrics(const StudyFile& file, const PreparedStudy& ps) {
  const Layer& root = file.root();
  const toml::node* sw = root.table->get("sweep");
  if (!sw) return;
  std::size_t i = 0;
  for (const auto& n : *sw->as_array()) {  // the sweeps in file order, as Study::sweeps
    const SweepConfig& sc = ps.study.sweeps[i++];
    const TableReader get(root, *n.as_table(), fmt::format("sweep \"{}\"", sc.name));
    const MetricSet known(ps, sc.runs);
    const std::string what = fmt::format("the cases of sweep \"{}\"", sc.name);
    if (!sc.select.empty())
      require_metric(known, sc.select, get.loc(get.node("select")), get.context(), "select", what);
    for (const auto& m : sc.stats)
      require_metric(known, m, get.loc(get.node("stats")), get.context(), "stats", what);
  }
}

}  // namespace vsclab::loader
