"""Controllers written in Python (docs/python.md, "Controllers in Python").

    import numpy as np
    import vsclab

    class Smc1(vsclab.Controller):
        '''u = u0 - K sgn(sigma), on the sliding variable of the slot's surface.'''
        schema = {"K": vsclab.Param(5.0, unit="N", doc="switching gain", min=0.0, min_open=True),
                  "u0": vsclab.Param(0.0, unit="N", doc="command offset")}

        def __init__(self, K, u0):
            super().__init__(num_inputs=1, num_outputs=1, input="sigma")
            self.K, self.u0 = K, u0

        def sample(self, s, memory, x, u):
            u[0] = self.u0 - self.K * np.sign(s.sigma[0])

    vsclab.register_controller("py_smc1", Smc1)
    vsclab.simulate(plant="mass_spring_damper", controller={"type": "py_smc1", "K": 8.0}, ...)

A law is sampled like a built-in one (controller.h): every `sample_period_s` the engine calls
``sample(s, memory, x, u)`` and holds the command u until the next sample. ``s`` has ``t`` [s],
``period_s`` [s] and the read-only arrays ``measured``, ``reference`` and ``sigma``; ``memory``
(size memory_size: the discrete state), ``x`` (size num_states, read-only here) and ``u`` (size
num_outputs) are NumPy views of the engine's buffers, valid during the call only (copy what you
keep). ``sample`` writes ``u`` in place, or returns the command (a number or num_outputs
numbers). ``reset(first, memory, x)`` sets memory and states from the first sample (default:
zeros); a law with continuous states implements ``derivatives(t, x, measured, reference, u, dx)``.
"""

import math as _math

from ._vsclab import ConfigError
from . import _vsclab

__all__ = ["Controller", "Param", "register_controller", "unregister_controller",
           "registered_controllers"]

_INPUTS = ("measurement", "sigma")


class Param:
    """One parameter of a Python controller's schema: its default (its type: a float, an int, a
    bool, a str with `choices`, or a list of floats), unit, doc and allowed range [min, max]
    (open ends with min_open / max_open). A study's value is checked against it as the loader
    checks a built-in's, and `vsclab describe NAME` lists it."""

    def __init__(self, default, unit="", doc="", min=None, max=None,  # noqa: A002
                 min_open=False, max_open=False, choices=None):
        self.default, self.unit, self.doc = default, unit, doc
        self.min, self.max, self.min_open, self.max_open = min, max, min_open, max_open
        self.choices = list(choices or [])

    def _type(self, name):
        d = self.default
        if isinstance(d, bool):
            return "bool"
        if isinstance(d, int):
            return "integer"
        if isinstance(d, float):
            return "real"
        if isinstance(d, str):
            if not self.choices:
                raise ConfigError(f"{name}: a text parameter needs its choices (Param(..., "
                                  "choices=[...]))")
            return "choice"
        if isinstance(d, (list, tuple)) and d and all(isinstance(v, (int, float)) for v in d):
            return "reals"
        raise ConfigError(f"{name}: default {d!r}: give a float, an int, a bool, a str with "
                          "choices or a non-empty list of floats")


def _specs(name, schema):
    """The schema as the C++ side reads it (bind_controller.cpp, spec_of)."""
    out = []
    for key, p in (schema or {}).items():
        if not isinstance(p, Param):
            p = Param(p)
        where = f"register_controller(\"{name}\"): parameter {key}"
        t = p._type(where)
        out.append({"name": str(key), "type": t, "default": p.default, "unit": p.unit,
                    "doc": p.doc, "choices": p.choices,
                    "lo": -_math.inf if p.min is None else float(p.min),
                    "hi": _math.inf if p.max is None else float(p.max),
                    "lo_open": bool(p.min_open), "hi_open": bool(p.max_open)})
    return out


class Controller:
    """Base class of a control law written in Python; register it with register_controller.

    The constructor declares the law's sizes: `num_inputs` (the measured channels it reads, or
    the size of sigma), `num_outputs` (its command), `memory_size` (its discrete state, updated
    in place at each sample), `num_states` (continuous states, integrated with the plant) and
    `input`: "measurement" (the law reads the measurement and the reference) or "sigma" (the
    sliding variable of the slot's surface). `memory_names` and `state_names` name the recorded
    columns (default m0, m1, ... and x0, x1, ...). Override sample(), and reset() or
    derivatives() when needed.
    """

    def __init__(self, num_inputs=1, num_outputs=1, memory_size=0, num_states=0,
                 input="measurement", memory_names=None, state_names=None):  # noqa: A002
        for key, v, least in (("num_inputs", num_inputs, 1), ("num_outputs", num_outputs, 1),
                              ("memory_size", memory_size, 0), ("num_states", num_states, 0)):
            if isinstance(v, bool) or not isinstance(v, int) or v < least:
                raise ConfigError(f"{type(self).__name__}: {key} = {v!r} must be an integer "
                                  f">= {least}")
        if input not in _INPUTS:
            raise ConfigError(f"{type(self).__name__}: input = {input!r} must be one of: "
                              + ", ".join(_INPUTS))
        self.num_inputs, self.num_outputs = num_inputs, num_outputs
        self.memory_size, self.num_states, self.input = memory_size, num_states, input
        self.memory_names = _names(self, "memory_names", memory_names, "m", memory_size)
        self.state_names = _names(self, "state_names", state_names, "x", num_states)

    def reset(self, first, memory, x):
        """Sets memory and states from the first sample `first` (default: zeros)."""
        memory[:] = 0.0
        x[:] = 0.0

    def sample(self, s, memory, x, u):
        """The command at the sample `s`: write u (or return it) and update memory."""
        raise NotImplementedError(f"{type(self).__name__}.sample")

    def derivatives(self, t, x, measured, reference, u, dx):
        """dx = dx/dt of the continuous states, with the held measurement and command."""
        raise NotImplementedError(f"{type(self).__name__} declares {self.num_states} continuous "
                                  "state(s) but no derivatives()")


def _names(law, key, names, prefix, n):
    names = [f"{prefix}{i}" for i in range(n)] if names is None else [str(v) for v in names]
    if len(names) != n:
        raise ConfigError(f"{type(law).__name__}: {key} has {len(names)} name(s), {n} expected")
    return names


_factories = {}  # name -> the factory (a Controller subclass or a callable returning one)


def register_controller(name, factory, schema=None, description=None, replace=False):
    """Registers a Python controller under `name`, for the studies of this process: a study
    (Study.load, Study.from_dict, simulate) then uses it as `controller = { type = "name", ... }`.

    `factory` is a Controller subclass or a callable; it is called with every parameter of
    `schema` as a keyword (the study's values, the defaults for the others) and returns the law.
    `schema` maps each parameter name to a Param (or to a plain default); default: the factory's
    `schema` attribute, or no parameters. A key the study gives that is not in the schema, or a
    value out of its range, is a ConfigError at its line, as for a built-in law. `description`:
    one line for `vsclab.list()` (default: the first line of the factory's docstring).

    A built-in name is refused; so is a name already registered from Python unless `replace`.
    The registration lives in this process only (the CLI and other processes never see it);
    unregister_controller(name) removes it. Studies loaded before either keep the law they were
    built with.
    """
    if not isinstance(name, str) or not name:
        raise ConfigError(f"register_controller: name = {name!r} must be a non-empty string")
    if not callable(factory):
        raise ConfigError(f"register_controller(\"{name}\"): the factory {factory!r} is not "
                          "callable")
    if name in _factories and not replace:
        raise ConfigError(f"register_controller: \"{name}\" is already registered from Python "
                          "(replace=True replaces it; unregister_controller removes it)")
    if schema is None:
        schema = getattr(factory, "schema", None) or {}
    if description is None:
        doc = (getattr(factory, "__doc__", None) or "").strip()
        description = doc.splitlines()[0] if doc else "a controller written in Python"
    origin = "python:" + getattr(factory, "__qualname__", type(factory).__name__)
    _vsclab._register_controller(name, description, origin, _specs(name, schema), bool(replace))
    _factories[name] = factory


def unregister_controller(name):
    """Removes the Python controller `name`; False when none of that name is registered."""
    if name not in _factories:
        return False
    _vsclab._unregister_controller(name)
    del _factories[name]
    return True


def registered_controllers():
    """The names of the controllers registered from Python."""
    return sorted(_factories)


def _create(name, params):
    """Builds the law `name` from its parameters (called by the engine with the GIL)."""
    law = _factories[name](**params)
    if not isinstance(law, Controller):
        raise TypeError(f"controller \"{name}\": the factory returned {law!r}, not a "
                        "vsclab.Controller")
    if not hasattr(law, "num_inputs"):
        raise TypeError(f"controller \"{name}\": {type(law).__name__}.__init__ did not call "
                        "vsclab.Controller.__init__")
    if law.num_states > 0 and type(law).derivatives is Controller.derivatives:
        raise ConfigError(f"controller \"{name}\": {type(law).__name__} declares "
                          f"{law.num_states} continuous state(s) but no derivatives()")
    return law
