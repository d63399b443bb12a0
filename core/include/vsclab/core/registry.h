#pragma once
/// \file registry.h
/// Registry<Interface>: component name → factory, one-line description and parameter schema.
/// Components are added by explicit registration functions (see catalog.h), never by static
/// self-registration objects, which linkers drop from static libraries.

#include <concepts>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "vsclab/core/coefficients.h"
#include "vsclab/core/params.h"
#include "vsclab/core/span.h"

namespace vsclab {

/// Message for an unknown name: lists the known ones and the nearest.
[[noreturn]] void throw_unknown_component(std::string_view kind, std::string_view name,
                                          const std::vector<std::string>& known);
[[noreturn]] void throw_duplicate_component(std::string_view kind, std::string_view name,
                                            std::string_view existing_origin,
                                            std::string_view new_origin);

template <class Interface>
class Registry {
 public:
  using Factory = std::function<std::unique_ptr<const Interface>(const ParamMap&)>;
  struct Entry {
    std::string name;
    std::string description;  ///< one line
    std::vector<ParamSpec> params;
    std::vector<ParamRule> rules;  ///< cross-field rules of the parameters (ParamSchema::rule)
    Factory factory;
    std::string origin;  ///< where it came from ("" on add(): the registry's origin)
    /// Built from other components by the study loader (the `sum` source from its terms), not
    /// from parameters: its factory refuses a parameter map.
    bool composite = false;
    /// Has no default: a user must give some parameters (a `table` source needs its points).
    bool needs_parameters = false;
    /// A component with a lane path: its coefficients (coefficients.h); both functions empty
    /// for a component without one.
    struct Coefficients {
      /// Of a parameter map, without building the component: the numbers a component built
      /// from the map evaluates with, and a ConfigError for every map its factory refuses.
      std::function<std::vector<double>(const ParamMap&)> of_params;
      /// Of a component built by this entry's factory.
      std::function<std::vector<double>(const Interface&)> of_component;
    } coefficients;
    /// A block with a lane path: its state at the start of a run for a parameter map, into a
    /// span of its number of states, without building it, and a ConfigError for every map its
    /// factory refuses (empty for other components).
    std::function<void(const ParamMap&, Span)> initial_state_of;
  };

  /// `kind` is the plural used in listings and messages ("plants", "controllers").
  explicit Registry(std::string kind) : kind_(std::move(kind)) {}

  const std::string& kind() const { return kind_; }
  /// The origin given to entries added without one ("built-in" by default; a plug-in's file).
  void set_origin(std::string origin) { origin_ = std::move(origin); }

  /// Throws ConfigError if the name is taken.
  void add(Entry e) {
    if (e.origin.empty()) e.origin = origin_;
    if (auto it = entries_.find(e.name); it != entries_.end())
      throw_duplicate_component(kind_, e.name, it->second.origin, e.origin);
    std::string key = e.name;
    entries_.emplace(std::move(key), std::move(e));
  }
  bool contains(std::string_view name) const { return entries_.find(name) != entries_.end(); }
  /// Throws ConfigError naming the known components if `name` is unknown.
  const Entry& at(std::string_view name) const {
    auto it = entries_.find(name);
    if (it == entries_.end()) throw_unknown_component(kind_, name, names());
    return it->second;
  }
  std::unique_ptr<const Interface> create(std::string_view name,
                                          const ParamMap& params = {}) const {
    return at(name).factory(params);
  }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    out.reserve(entries_.size());
    for (const auto& kv : entries_) out.push_back(kv.first);
    return out;
  }
  const std::map<std::string, Entry, std::less<>>& entries() const { return entries_; }

 private:
  std::string kind_;
  std::string origin_ = "built-in";
  std::map<std::string, Entry, std::less<>> entries_;
};

/// Throws ConfigError unless `reported` (the type name a default-built component gives its base
/// class) and `schema_name` (its parameter schema's component name) are both `name`: a
/// component's name is written once (its kName) and checked here, where it is registered.
void check_component_name(std::string_view kind, std::string_view name, std::string_view reported,
                          std::string_view schema_name);

/// Whether a component's default parameters build it (add_component checks that they do), or
/// it has no default and needs some parameters (a table of points).
enum class Defaults { Build, None };

/// Registers a component class `C` that has `using Params = ...;` with a static
/// `Params::schema()` and a constructor `C(const Params&)`, under `name`. Its schema must carry
/// that name, and with Defaults::Build a default-built `C` must report it as its type_name()
/// (check_component_name); a default that does not build is refused then. A `C` with a lane path
/// must have `static Coefficients<double> coefficients_of(const Params&)` (coefficients.h), which
/// gives the entry's `coefficients`, and a block with one `static void initial_state_of(const
/// Params&, Span x0)`, which gives its `initial_state_of`.
template <class C, class Interface>
void add_component(Registry<Interface>& r, std::string name, std::string description,
                   Defaults defaults = Defaults::Build) {
  using P = typename C::Params;
  std::string reported = name;
  if (defaults == Defaults::Build) {
    try {
      reported = C(P{}).type_name();
    } catch (const std::exception& e) {
      throw ConfigError(r.kind() + ": \"" + name +
                        "\" cannot be registered: its default parameters do not build (" +
                        e.what() + ")");
    }
  }
  check_component_name(r.kind(), name, reported, P::schema().component());
  typename Registry<Interface>::Entry e;
  e.name = std::move(name);
  e.description = std::move(description);
  e.params = P::schema().specs();
  e.rules = P::schema().rules();
  e.needs_parameters = defaults == Defaults::None;
  e.factory = [](const ParamMap& m) -> std::unique_ptr<const Interface> {
    return std::make_unique<C>(P::schema().from_map(m));
  };
  if constexpr (has_lane_coefficients<C>()) {
    using Numbers = typename C::template Coefficients<double>;
    static_assert(
        requires(const P& p) {
          { C::coefficients_of(p) } -> std::same_as<Numbers>;
        },
        "a component with a lane path needs static Coefficients<double> coefficients_of(const "
        "Params&), which its constructor calls (coefficients.h)");
    const auto numbers = [](const Numbers& c) { return std::vector<double>(c.begin(), c.end()); };
    e.coefficients.of_params = [numbers](const ParamMap& m) {
      return numbers(C::coefficients_of(P::schema().from_map(m)));
    };
    e.coefficients.of_component = [numbers](const Interface& i) {
      return numbers(dynamic_cast<const C&>(i).coefficients());
    };
    if constexpr (requires(const C& c, Span x0) { c.initial_state(x0); }) {  // a block
      static_assert(
          requires(const P& p, Span x0) { C::initial_state_of(p, x0); },
          "a block with a lane path needs static void initial_state_of(const Params&, Span), "
          "which FusedBlock's do_initial_state calls (fused_block.h)");
      e.initial_state_of = [](const ParamMap& m, Span x0) {
        const P p = P::schema().from_map(m);
        C::coefficients_of(p);  // the constructor's checks
        C::initial_state_of(p, x0);
      };
    }
  }
  r.add(std::move(e));
}

/// The same under the class's own name, `C::kName`: the usual way to register a component.
template <class C, class Interface>
void add_component(Registry<Interface>& r, std::string description,
                   Defaults defaults = Defaults::Build) {
  add_component<C>(r, std::string(C::kName), std::move(description), defaults);
}

}  // namespace vsclab
