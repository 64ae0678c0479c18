"""Function signatures read from the source, so a workflow can bind its arguments while planning.

Only the standard library is used and nothing is imported: :func:`check_call` parses the module
that defines a rotorabs function and checks a set of argument names against its parameters (unknown
names, missing required ones), so a misspelt argument in a rule fails ``snakemake -n``.
"""

from __future__ import annotations

import ast
from dataclasses import dataclass
from functools import cache

from rotorabs.provenance import module_file


@dataclass(frozen=True)
class Signature:
    """Parameter names of a function, the required ones, and whether it takes ``**kwargs``."""

    names: tuple
    required: frozenset
    var_keyword: bool


@cache
def _functions(module: str) -> dict:
    """``{name: Signature}`` of the top-level functions of rotorabs module ``module`` (parsed once)."""
    path = module_file(module)
    if path is None:
        raise TypeError(f"module {module} not found")
    out = {}
    for node in ast.parse(path.read_text()).body:
        if isinstance(node, ast.FunctionDef):
            a = node.args
            positional = [*a.posonlyargs, *a.args]
            with_default = {p.arg for p in positional[len(positional) - len(a.defaults):]}
            with_default |= {p.arg for p, d in zip(a.kwonlyargs, a.kw_defaults, strict=True) if d is not None}
            names = tuple(p.arg for p in (*positional, *a.kwonlyargs))
            out[node.name] = Signature(names, frozenset(set(names) - with_default), a.kwarg is not None)
    return out


def signature(dotted: str) -> Signature:
    """The signature of the top-level function ``rotorabs.<module>.<name>`` (``dotted``)."""
    module, _, name = dotted.rpartition(".")
    try:
        return _functions(module)[name]
    except KeyError:
        raise TypeError(f"{dotted}: no function {name!r} defined in module {module}") from None


def check_call(dotted: str, names) -> None:
    """Raise ``TypeError`` unless calling ``dotted`` with keyword arguments ``names`` binds."""
    sig = signature(dotted)
    names = list(names)
    unknown = [n for n in names if n not in sig.names] if not sig.var_keyword else []
    missing = sorted(sig.required - set(names))
    duplicated = sorted({n for n in names if names.count(n) > 1})
    problems = []
    if unknown:
        problems.append(f"unexpected argument(s) {unknown}; its parameters are {list(sig.names)}")
    if missing:
        problems.append(f"missing required argument(s) {missing}")
    if duplicated:
        problems.append(f"argument(s) given twice {duplicated}")
    if problems:
        raise TypeError(f"{dotted}(): " + "; ".join(problems))
