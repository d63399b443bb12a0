"""A study given as a Python dict, written as the text of a study file.

``Study.from_dict`` sends this text through the same loader as a file, so a dict is validated
exactly like the TOML it stands for and its errors are the loader's. Tables become ``[table]``
sections, lists of tables ``[[table]]`` sections, and tables below those inline tables, each key
on its own line so that an error's ``line:col`` points at it.
"""

import json
import math
import numbers
import re

from ._vsclab import ConfigError

_BARE_KEY = re.compile(r"^[A-Za-z0-9_-]+$")


def _string(s):
    """A TOML basic string: JSON's escapes (TOML's own) for the quote, the backslash and the
    control characters, every other character as itself (TOML has no surrogate pairs, which
    JSON's ASCII form writes for a character beyond U+FFFF), DEL escaped as TOML asks."""
    return json.dumps(s, ensure_ascii=False).replace("\x7f", "\\u007f")


def _key(k, path):
    if not isinstance(k, str):
        raise ConfigError(f"{path}: key {k!r} is a {type(k).__name__}; keys must be strings")
    return k if _BARE_KEY.match(k) else _string(k)


def _is_table(v):
    return isinstance(v, dict)


def _is_table_list(v):
    return isinstance(v, (list, tuple)) and len(v) > 0 and all(isinstance(x, dict) for x in v)


def _value(v, path):
    """The TOML text of one value (a scalar, an array or an inline table)."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, numbers.Integral):
        return str(int(v))
    if isinstance(v, numbers.Real):
        f = float(v)
        if math.isnan(f):
            return "nan"
        if math.isinf(f):
            return "inf" if f > 0 else "-inf"
        return repr(f)
    if isinstance(v, str):
        return _string(v)
    if isinstance(v, dict):
        items = ", ".join(f"{_key(k, path)} = {_value(x, f'{path}.{k}')}" for k, x in v.items())
        return "{ " + items + " }" if items else "{}"
    if isinstance(v, (list, tuple)) or type(v).__name__ == "ndarray":
        return "[" + ", ".join(_value(x, f"{path}[{i}]") for i, x in enumerate(list(v))) + "]"
    raise ConfigError(
        f"{path} = {v!r}: a {type(v).__name__} is not a study-file value "
        "(allowed: bool, int, float, str, list, dict)")


def _table_body(d, path, lines):
    """The `key = value` lines of a table; returns its sub-tables and lists of tables."""
    nested = []
    for k, v in d.items():
        where = f"{path}.{k}" if path else str(k)
        if path == "" and (_is_table(v) or _is_table_list(v)):
            nested.append((k, v))
        else:
            lines.append(f"{_key(k, where)} = {_value(v, where)}")
    return nested


def dumps(study, source="<dict>"):
    """The study-file text of `study` (a dict); ConfigError for a value TOML cannot hold."""
    if not isinstance(study, dict):
        raise ConfigError(f"{source}: a study is a dict of tables, not a {type(study).__name__}")
    lines = []
    for k, v in _table_body(study, "", lines):
        if _is_table(v):
            lines.append(f"\n[{_key(k, k)}]")
            _sections(v, str(k), lines)
        else:
            for i, t in enumerate(v):
                lines.append(f"\n[[{_key(k, k)}]]")
                _sections(t, f"{k}[{i}]", lines)
    return "\n".join(lines) + "\n"


def _sections(d, path, lines):
    """A section's keys; its own tables and lists of tables as dotted sections (report.convergence)."""
    later = []
    for k, v in d.items():
        where = f"{path}.{k}"
        if _is_table_list(v) and path.isidentifier():
            later.append((k, v))
        else:
            lines.append(f"{_key(k, where)} = {_value(v, where)}")
    for k, v in later:
        for i, t in enumerate(v):
            lines.append(f"\n[[{path}.{_key(k, k)}]]")
            for kk, vv in t.items():
                lines.append(f"{_key(kk, f'{path}.{k}[{i}].{kk}')} = "
                             f"{_value(vv, f'{path}.{k}[{i}].{kk}')}")
