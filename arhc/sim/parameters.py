"""Scenario parameters: a default and a rule per key, and the one validation of overrides.

Every scenario declares its parameters as :class:`Param` (default + rule) in a mapping, nested
one level for groups such as ``weights``.  :func:`resolve` merges user overrides over the
defaults and checks each value against its rule, so a bad value fails before any simulation
with a :class:`ParameterError` naming the key, the value and what is allowed.  The CLI and the
Snakemake parse-time checks both call it.

Rules are strict where a silent coercion would change a run: booleans are not numbers, an
integer key does not accept 2.7, every number is finite (``10**400`` too: it is refused, not an
``OverflowError``), and every size, count and duration has an upper bound with its reason
(``why``), so that a typo cannot start a run that fills the memory or never ends.  Numeric strings such as ``"1e10"``
are accepted for real-valued keys because YAML 1.1 (PyYAML) reads ``1e10`` as a string.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Mapping


class ParameterError(ValueError):
    """A parameter override that is unknown or breaks its rule (the message names the key)."""


def _number(value: Any) -> float | None:
    """``value`` as a float if it is a real number (or a numeric string), else ``None``."""
    if isinstance(value, bool):
        return None
    try:
        if isinstance(value, (int, float)):
            return float(value)
        if isinstance(value, str):
            return float(value)
    except (ValueError, OverflowError):  # OverflowError: an integer beyond any float (10**400)
        return None
    return None


@dataclass(frozen=True)
class Real:
    """A finite real number, optionally bounded: ``low <= x`` (or ``low < x`` if ``open_low``), ``x <= high``
    (``why``: the reason for the bounds, in the message)."""

    low: float | None = None
    open_low: bool = False
    high: float | None = None
    why: str = ""

    def describe(self) -> str:
        bounds = []
        if self.low is not None:
            bounds.append(f"{'>' if self.open_low else '>='} {self.low:g}")
        if self.high is not None:
            bounds.append(f"<= {self.high:g}")
        return "a finite number" + (" " + " and ".join(bounds) if bounds else "") + (f" ({self.why})" if self.why else "")

    def check(self, value: Any) -> float:
        x = _number(value)
        ok = x is not None and math.isfinite(x)
        if ok and self.low is not None:
            ok = x > self.low if self.open_low else x >= self.low
        if ok and self.high is not None:
            ok = x <= self.high
        if not ok:
            raise ParameterError(self.describe())
        return x


@dataclass(frozen=True)
class Count:
    """A whole number from ``low`` to ``high`` (``2.0`` is accepted as 2; ``2.7`` and ``true`` are not);
    ``why`` gives the reason for the upper bound."""

    low: int
    high: int
    why: str

    def describe(self) -> str:
        return f"a whole number from {self.low} to {self.high} ({self.why})"

    def check(self, value: Any) -> int:
        x = _number(value) if not isinstance(value, str) else None
        if x is None or not math.isfinite(x) or x != int(x) or not self.low <= x <= self.high:
            raise ParameterError(self.describe())
        return int(x)


@dataclass(frozen=True)
class Choice:
    """One of a fixed set of names."""

    options: tuple[str, ...]

    def describe(self) -> str:
        return f"one of {list(self.options)}"

    def check(self, value: Any) -> str:
        if value not in self.options:
            raise ParameterError(self.describe())
        return value


@dataclass(frozen=True)
class Vector:
    """A list of ``n`` finite numbers (a point, a pose, a velocity)."""

    n: int

    def describe(self) -> str:
        return f"a list of {self.n} finite numbers"

    def check(self, value: Any) -> list[float]:
        if not isinstance(value, (list, tuple)) or len(value) != self.n:
            raise ParameterError(self.describe())
        numbers = [_number(v) for v in value]
        if any(x is None or not math.isfinite(x) for x in numbers):
            raise ParameterError(self.describe())
        return numbers


@dataclass(frozen=True)
class Interval:
    """``[low, high]`` with finite ``low < high``."""

    def describe(self) -> str:
        return "a list [low, high] of two finite numbers with low < high"

    def check(self, value: Any) -> list[float]:
        try:
            low, high = Vector(2).check(value)
        except ParameterError:
            raise ParameterError(self.describe()) from None
        if not low < high:
            raise ParameterError(self.describe())
        return [low, high]


Rule = Real | Count | Choice | Vector | Interval

#: Rules used by several scenarios.
POSITIVE = Real(0.0, open_low=True)
NON_NEGATIVE = Real(0.0)
ANY_REAL = Real()
POINT = Vector(2)
FRACTION = Real(0.0, open_low=True, high=1.0)
#: A mission's flight time [s]: a typo must not start a run that never ends.
FLIGHT_TIME = Real(0.0, open_low=True, high=3600.0, why="an hour is 72,000 steps of 20 Hz; the paper's flights last minutes")


@dataclass(frozen=True)
class Param:
    """A parameter's default value and the rule every value of it must satisfy."""

    default: Any
    rule: Rule


Spec = Mapping[str, "Param | Mapping[str, Param]"]


def defaults(spec: Spec) -> dict[str, Any]:
    """The default values of a spec, as plain (deep-copied) data."""
    return {
        key: defaults(entry) if isinstance(entry, Mapping) else _plain(entry.default)
        for key, entry in spec.items()
    }


def _plain(value: Any) -> Any:
    return list(value) if isinstance(value, (list, tuple)) else value


def resolve(spec: Spec, overrides: Mapping[str, Any] | None, where: str) -> dict[str, Any]:
    """Defaults of ``spec`` overridden by ``overrides``, each value checked against its rule.

    Parameters
    ----------
    spec : the scenario's parameters.
    overrides : user values (``None`` for none); groups (e.g. ``weights``) are merged key by key.
    where : what the parameters belong to, for the messages (e.g. ``"scenario 'nav-fixed'"``).

    Raises
    ------
    ParameterError
        naming the key, the value given and what is allowed.
    """
    if overrides is not None and not isinstance(overrides, Mapping):
        raise ParameterError(f"parameters of {where} must be a mapping of name: value, got {overrides!r}")
    merged = defaults(spec)
    for key, value in (overrides or {}).items():
        entry = spec.get(key)
        if entry is None:
            raise ParameterError(f"unknown parameter {key!r} for {where}; known: {sorted(spec)}")
        if isinstance(entry, Mapping):
            if not isinstance(value, Mapping):
                raise ParameterError(f"parameter {key!r} of {where} must be a mapping with keys {sorted(entry)}, got {value!r}")
            for sub, sub_value in value.items():
                if sub not in entry:
                    raise ParameterError(f"unknown parameter {key}.{sub!r} for {where}; known: {sorted(entry)}")
                merged[key][sub] = check_value(f"{key}.{sub}", entry[sub].rule, sub_value, where)
        else:
            merged[key] = check_value(key, entry.rule, value, where)
    return merged


def check_value(key: str, rule: Rule, value: Any, where: str) -> Any:
    """``value`` checked against ``rule`` (and normalised: floats, lists); the error names ``key``."""
    try:
        return rule.check(value)
    except ParameterError as error:
        shown = repr(value) if len(repr(value)) <= 40 else f"{repr(value)[:20]}... ({len(repr(value))} characters)"
        raise ParameterError(f"parameter {key!r} of {where} must be {error}, got {shown}") from None
