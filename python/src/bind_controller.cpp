// Controllers written in Python (vsclab.Controller, python/vsclab/controllers.py; docs/python.md,
// "Controllers in Python"): the C++ Controller that calls a Python law, and its registration
// in the session catalog under a name that studies use like a built-in one.
//
// The engine calls a controller from its worker threads, with the GIL released (interruptible.h):
// every call into Python takes the GIL first (gil_scoped_acquire), so a study with jobs = 2 runs
// its Python laws one at a time and its C++ blocks in parallel. The engine's buffers reach Python
// as NumPy views (no copy): memory, the states x and the command u writable, the measurement,
// the reference and sigma read-only; they are valid during the call only.
#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "bindings.h"
#include "session_catalog.h"
#include "vsclab/core/controller.h"
#include "vsclab/core/error.h"

namespace py = pybind11;

namespace vsclab::python {
namespace {

/// A NumPy view of `s` (no copy); read-only unless `writable`.
py::array view(const double* data, std::size_t n, bool writable) {
  py::array_t<double> a(static_cast<py::ssize_t>(n), data, py::none());
  if (!writable)
    py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}
py::array view(Span s) { return view(s.data(), s.size(), true); }
py::array view(ConstSpan s) { return view(s.data(), s.size(), false); }

/// The GIL for a call from an engine thread. A gil_scoped_acquire alone, on a thread that has
/// no Python thread state (the engine's workers), makes one and deletes it when the scope ends,
/// at every call: tens of µs, most of a call's cost. The first call of such a thread keeps its
/// thread state (inc_ref) until the thread ends (the engine's threads end within run()).
class CallGil {
 public:
  CallGil() : fresh_(PyGILState_GetThisThreadState() == nullptr) {
    if (fresh_) {
      gil_.inc_ref();
      kept().held = true;
    }
  }

 private:
  struct Kept {
    bool held = false;
    ~Kept() {
      if (!held) return;
      py::gil_scoped_acquire gil;
      gil.dec_ref();  // the count of the first call: the thread state goes with `gil`
    }
  };
  static Kept& kept() {
    thread_local Kept k;
    return k;
  }
  bool fresh_;  // before gil_: whether this thread had a thread state before
  py::gil_scoped_acquire gil_;
};

/// What a Python law's sample() and reset() get as `sample`: the ControllerSample of the call.
struct SampleView {
  ControllerSample s;
};

/// The sizes a vsclab.Controller declared (its __init__ checked them).
struct Declared {
  int num_inputs = 1, num_outputs = 1, memory_size = 0, num_states = 0;
  ControllerInput input = ControllerInput::Measurement;
  std::vector<std::string> memory_names, state_names;
};

Declared declared_by(const py::object& law) {
  Declared d;
  d.num_inputs = law.attr("num_inputs").cast<int>();
  d.num_outputs = law.attr("num_outputs").cast<int>();
  d.memory_size = law.attr("memory_size").cast<int>();
  d.num_states = law.attr("num_states").cast<int>();
  d.input = law.attr("input").cast<std::string>() == "sigma" ? ControllerInput::SlidingVariable
                                                             : ControllerInput::Measurement;
  d.memory_names = law.attr("memory_names").cast<std::vector<std::string>>();
  d.state_names = law.attr("state_names").cast<std::vector<std::string>>();
  return d;
}

/// A control law written in Python: the Controller the engine sees. Immutable like every
/// controller (the Python object's own attributes are the user's business; the state the
/// engine owns is memory and x). The bound methods are looked up once, here.
class PythonLaw final : public Controller {
 public:
  PythonLaw(const std::string& name, py::object law, const Declared& d)
      : Controller(name, d.num_inputs, d.num_outputs, d.memory_size, d.num_states, d.input),
        law_(std::move(law)),
        sample_(law_.attr("sample")),
        reset_(law_.attr("reset")),
        derivatives_(law_.attr("derivatives")),
        memory_names_(d.memory_names),
        state_names_(d.state_names) {}
  ~PythonLaw() override {
    const CallGil gil;  // the Python references go with the GIL held
    law_ = sample_ = reset_ = derivatives_ = py::object();
  }
  PythonLaw(const PythonLaw&) = delete;
  PythonLaw& operator=(const PythonLaw&) = delete;
  std::vector<std::string> memory_names() const override { return memory_names_; }
  std::vector<std::string> state_names() const override { return state_names_; }

 private:
  void do_reset(const ControllerSample& first, Span memory, Span x) const override {
    const CallGil gil;
    try {
      reset_(SampleView{first}, view(memory), view(x));
    } catch (py::error_already_set& e) {
      raise(e, "reset", first.t);
    }
  }
  void do_sample(const ControllerSample& s, Span memory, ConstSpan x, Span u) const override {
    const CallGil gil;
    try {
      const py::object r = sample_(SampleView{s}, view(memory), view(x), view(u));
      if (!r.is_none()) write_command(r, u, s.t);
    } catch (py::error_already_set& e) {
      raise(e, "sample", s.t);
    }
  }
  void do_derivatives(double t, ConstSpan x, ConstSpan measured, ConstSpan reference, ConstSpan u,
                      Span dx) const override {
    const CallGil gil;
    try {
      derivatives_(t, view(x), view(measured), view(reference), view(u), view(dx));
    } catch (py::error_already_set& e) {
      raise(e, "derivatives", t);
    }
  }

  /// sample() returned the command instead of writing it into u: a number (one output) or a
  /// sequence of num_outputs() numbers.
  void write_command(const py::object& r, Span u, double t) const {
    const auto a = py::array_t<double, py::array::forcecast>::ensure(r);
    if (!a || a.size() != static_cast<py::ssize_t>(u.size())) {
      PyErr_SetString(PyExc_ValueError,
                      fmt::format("returned {} (a command of {} value(s) or None is expected, "
                                  "the controller has {} output(s))",
                                  py::repr(r).cast<std::string>(), a ? a.size() : 0, u.size())
                          .c_str());
      py::error_already_set e;
      raise(e, "sample", t);
    }
    const double* v = a.data();
    for (std::size_t i = 0; i < u.size(); ++i) u[i] = v[i];
  }

  /// Raises a RuntimeError naming the controller, the method and the time, from the exception
  /// the Python law raised (its __cause__). It reaches Python out of Study.run().
  [[noreturn]] void raise(py::error_already_set& e, const char* method, double t) const {
    const std::string what = fmt::format(
        "controller \"{}\" (Python): {}() at t = {} s raised {}: {}", type_name(), method, t,
        e.type().attr("__name__").cast<std::string>(), py::str(e.value()).cast<std::string>());
    py::raise_from(e, PyExc_RuntimeError, what.c_str());
    throw py::error_already_set();
  }

  py::object law_, sample_, reset_, derivatives_;
  std::vector<std::string> memory_names_, state_names_;
};

ParamType param_type(const std::string& t) {
  if (t == "real") return ParamType::Real;
  if (t == "integer") return ParamType::Integer;
  if (t == "bool") return ParamType::Bool;
  if (t == "choice") return ParamType::Choice;
  if (t == "reals") return ParamType::RealList;
  throw ConfigError("register_controller: unknown parameter type \"" + t + "\"");
}

ParamValue param_value(ParamType t, const py::handle& v) {
  switch (t) {
    case ParamType::Real:
      return v.cast<double>();
    case ParamType::Integer:
      return v.cast<std::int64_t>();
    case ParamType::Bool:
      return v.cast<bool>();
    case ParamType::Choice:
    case ParamType::Path:
      return v.cast<std::string>();
    case ParamType::RealList:
      return v.cast<std::vector<double>>();
  }
  return 0.0;
}

py::object to_python(const ParamValue& v) {
  return std::visit([](const auto& x) -> py::object { return py::cast(x); }, v);
}

/// The ParamSpec of one entry of the Python schema (controllers.py, _specs()).
ParamSpec spec_of(const std::string& controller, const py::dict& d) {
  ParamSpec s;
  s.name = d["name"].cast<std::string>();
  s.type = param_type(d["type"].cast<std::string>());
  s.unit = d["unit"].cast<std::string>();
  s.doc = d["doc"].cast<std::string>();
  s.range.lo = d["lo"].cast<double>();
  s.range.hi = d["hi"].cast<double>();
  s.range.lo_open = d["lo_open"].cast<bool>();
  s.range.hi_open = d["hi_open"].cast<bool>();
  s.choices = d["choices"].cast<std::vector<std::string>>();
  if (s.type == ParamType::RealList) s.min_size = 1;
  s.default_value = s.coerce(param_value(s.type, d["default"]), controller);  // its own rule
  return s;
}

/// Builds the Python law `name` from the parameters of a study (only the keys it set): every
/// key known and checked as the loader checks a built-in's, the defaults filled in, then
/// vsclab.controllers._create(name, params), with the GIL.
std::unique_ptr<const Controller> create(const std::string& name,
                                         const std::vector<ParamSpec>& specs, const ParamMap& m) {
  ParamMap full;
  for (const ParamSpec& s : specs) full.emplace(s.name, s.default_value);
  for (const auto& [key, value] : m) {
    const ParamSpec* spec = nullptr;
    for (const ParamSpec& s : specs)
      if (s.name == key) spec = &s;
    if (!spec) throw_unknown_key(name, key, specs);
    full[key] = spec->coerce(value, name);
  }
  const CallGil gil;
  try {
    py::dict kw;
    for (const auto& [key, value] : full) kw[py::str(key)] = to_python(value);
    py::object law = py::module_::import("vsclab.controllers").attr("_create")(name, kw);
    return std::make_unique<PythonLaw>(name, law, declared_by(law));
  } catch (py::error_already_set& e) {
    // A ValueError of the law's constructor (vsclab.ConfigError among them) is bad input: a
    // ConfigError, which the loader reports at the run that set the parameters.
    if (!e.matches(PyExc_ValueError)) throw;
    throw ConfigError(fmt::format("{} (Python): {}", name, py::str(e.value()).cast<std::string>()));
  }
}

void register_controller(const std::string& name, const std::string& description,
                         const std::string& origin, const py::list& schema, bool replace) {
  Registry<Controller>::Entry e;
  e.name = name;
  e.description = description;
  e.origin = origin;
  for (const auto& d : schema) e.params.push_back(spec_of(name, d.cast<py::dict>()));
  e.factory = [name, specs = e.params](const ParamMap& m) { return create(name, specs, m); };
  add_session_controller(std::move(e), replace);
}

}  // namespace

void bind_controller(py::module_& m) {
  py::class_<SampleView>(m, "ControllerSample",
                         "What a controller sees at a sample instant (valid during the call): "
                         "t [s], period_s [s], measured, reference, sigma (read-only arrays).")
      .def_property_readonly("t", [](const SampleView& v) { return v.s.t; })
      .def_property_readonly("period_s", [](const SampleView& v) { return v.s.period_s; })
      .def_property_readonly("measured", [](const SampleView& v) { return view(v.s.measured); })
      .def_property_readonly("reference", [](const SampleView& v) { return view(v.s.reference); })
      .def_property_readonly("sigma", [](const SampleView& v) { return view(v.s.sigma); });
  m.def("_register_controller", &register_controller, py::arg("name"), py::arg("description"),
        py::arg("origin"), py::arg("schema"), py::arg("replace"));
  m.def("_unregister_controller", &remove_session_controller, py::arg("name"));
}

}  // namespace vsclab::python
