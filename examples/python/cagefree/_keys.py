"""_keys: the bearing's parameters and the simulation's options, by name.

Both are keyed families of the C API (cf_param_*, cf_sim_option_*) with a
definition struct holding one field per key; one class serves both so
that the two definitions are built, read and their refusals worded alike.
"""

from __future__ import annotations

import ctypes
import math
import numbers
from typing import Any, Callable, Mapping, Union

from . import _library as L
from ._args import number_text, unknown_name
from ._errors import EDOM, EINVAL, ArgumentTypeError, CagefreeError, check, error, refusal

Value = Union[int, float]  # a whole-number key's value is an int


class Keys:
    """One keyed family: names, units, ranges, defaults, which keys take only
    whole numbers, the words some keys take for their numbers, and the
    definitions built from keyword arguments."""

    def __init__(self, what: str, keys: str, defs: str, struct: type[ctypes.Structure],
                 words: Mapping[str, Mapping[str, int]] | None = None) -> None:
        self.what = what  # "bearing parameter", for messages
        # cf_param_... and cf_sim_option_...: the two families differ in their prefix only
        count, name, self._unit, self._from_name, self._bounds, self._default = (
            getattr(L.lib, keys + f)
            for f in ("count", "name", "unit", "from_name", "bounds", "default"))
        self._init, self._set = (getattr(L.lib, defs + f) for f in ("init", "set"))
        self._struct = struct
        self.words = dict(words or {})  # {key name: {word: value}}
        self.names = tuple(L.text(name(i)) for i in range(count()))
        self._whole = frozenset(k for k in range(len(self.names)) if self._probe_whole(k))

    def _probe_whole(self, key: int) -> bool:
        """Whether the key takes whole numbers only. The library says so by
        refusing a value half-way between two whole numbers of its range."""
        lo, hi, _ = self.range(key)
        if lo != math.floor(lo) or lo + 0.5 > hi:
            return False
        return self._set(ctypes.byref(self.blank()), key, lo + 0.5) == EDOM

    def key(self, name: Any, where: str) -> int:
        """The key of `name`, or an error listing every name."""
        key = ctypes.c_int()
        if not isinstance(name, str) or self._from_name(name.encode(), ctypes.byref(key)) != 0:
            raise unknown_name(self.what, name, self.names, where)
        return key.value

    def range(self, key: int) -> tuple[float, float, str]:
        """(min, max, unit) the key accepts on its own."""
        lo, hi = ctypes.c_double(), ctypes.c_double()
        check(self._bounds(key, ctypes.byref(lo), ctypes.byref(hi)), self.what)
        return lo.value, hi.value, L.text(self._unit(key))

    def value(self, key: int, raw: float) -> Value:
        """A value read from the library, as an int for a whole-number key."""
        return int(raw) if key in self._whole else raw

    def default(self, key: int) -> Value:
        """The key's default (a new handle's value)."""
        raw = ctypes.c_double()
        check(self._default(key, ctypes.byref(raw)), self.what)
        return self.value(key, raw.value)

    def _allowed(self, key: int, shown: str) -> str:
        """'name = shown: allowed range [min, max] unit' with the key's other rules."""
        lo, hi, unit = self.range(key)
        name = self.names[key]
        text = "%s = %s: allowed range [%s, %s] %s" % (
            name, shown, number_text(lo), number_text(hi),
            "(a plain number)" if unit == "1" else unit)
        if key in self._whole:
            text += ", whole numbers only"
        words = self.words.get(name)
        if words:
            text += ", or " + ", ".join("%r (%d)" % kv for kv in words.items())
        return text

    def _number(self, key: int, value: Any, where: str) -> float:
        """value as the C API takes it: a finite number, or a word ('rk4',
        'bunched') of the key looked up; a number given as a string is none."""
        words = self.words.get(self.names[key], {})
        if isinstance(value, str) and value in words:
            return float(words[value])
        if isinstance(value, numbers.Real):
            x = float(value)
            if math.isfinite(x):
                return x
            raise refusal(EINVAL, where, self._allowed(key, number_text(x)))
        if isinstance(value, str):
            raise refusal(EINVAL, where, self._allowed(key, repr(value)))
        raise ArgumentTypeError(EINVAL, where, self._allowed(key, repr(value)))

    def _refused(self, code: int, where: str, key: int, value: float) -> CagefreeError:
        """The error for `value` refused for `key`, saying what the key accepts
        when it is the key's own range that refused it."""
        lo, hi, _ = self.range(key)
        if lo <= value <= hi and (key not in self._whole or value == math.floor(value)):
            return error(code, where)  # not this key's range: say no more
        return error(code, where, self._allowed(key, number_text(value)))

    def put(self, setter: Callable[..., int], target: Any, name: Any, value: Any,
            where: str) -> None:
        """setter(target, key, value) for one keyword (a cf_*_def_set or
        cf_sim_set), raising an error that names the key and its range."""
        key = self.key(name, where)
        x = self._number(key, value, where)
        rc = setter(target, key, x)
        if rc != 0:
            raise self._refused(rc, where, key, x)

    def blank(self) -> ctypes.Structure:
        """A definition holding the library's defaults."""
        d = L.sized(self._struct)
        check(self._init(ctypes.byref(d)), self.what)
        return d

    def definition(self, values: Mapping[str, Any], where: str,
                   base: ctypes.Structure | None = None) -> ctypes.Structure:
        """A definition: `base` (default: the library's defaults) with the
        fields of `values` changed, each checked on its own range."""
        d = self.blank() if base is None else base
        for name, value in values.items():
            self.put(self._set, ctypes.byref(d), name, value, where)
        return d

    def read(self, getter: Callable[..., int], handle: Any) -> ctypes.Structure:
        """A handle's definition, from its cf_*_get_def."""
        d = L.sized(self._struct)
        check(getter(handle, ctypes.byref(d)), self.what)
        return d

    def values(self, d: ctypes.Structure) -> dict[str, Value]:
        """{name: value} of a definition, in key order."""
        return {n: self.value(k, getattr(d, n)) for k, n in enumerate(self.names)}

    def changed_text(self, d: ctypes.Structure) -> list[str]:
        """'name=value' of each field of d away from its default, a word
        where the key has one: the keywords that make d again."""
        items = []
        for key, name in enumerate(self.names):
            value = self.value(key, getattr(d, name))
            if value != self.default(key):
                words = {v: w for w, v in self.words.get(name, {}).items()}
                items.append("%s=%s" % (name, repr(words[int(value)]) if value in words
                                        else number_text(value)))
        return items


# Enumerations whose values the C headers fix for ever (the ABI).
REGIONS = ("conventional", "entry", "recess", "exit")
FREQUENCIES = {"ftf": 0, "bpfo": 1, "bpfi": 2, "bsf": 3}
INTEGRATORS = {"rk4": 0, "dopri5": 1, "ros34pw2": 2}
BALL_STARTS = {"even": 0, "bunched": 1}
CONTACT_MODELS = {"groove": 0, "fixed_angle": 1}
BALL_MODELS = {"orbital": 0, "spin": 1, "paper": 2}
TRACTIONS = {"coulomb": 0, "tanh": 1}
BALL_QUANTITIES = {"angle": 0, "speed": 1, "gap": 2, "force": 3, "region": 4, "spin": 5}
STATS = ("time", "steps", "rejected", "rhs_evals", "events", "collisions", "min_gap",
         "first_collision", "collision_rate", "gap_spread")
EVENT_TYPES = ("collision_start", "collision_end", "recess_enter", "recess_leave")
IMPACT_STATES = ("none", "hit", "hit_unloaded")
HERTZ_METHODS = {"exact": 0, "hamrock_brewe": 1}
WINDOWS = {"rectangular": 0, "hann": 1}

PARAMS = Keys("bearing parameter", "cf_param_", "cf_bearing_def_", L.BearingDef)
OPTIONS = Keys("simulation option", "cf_sim_option_", "cf_sim_def_", L.SimDef,
               {"integrator": INTEGRATORS, "ball_start": BALL_STARTS,
                "contact_model": CONTACT_MODELS, "ball_model": BALL_MODELS,
                "traction": TRACTIONS})
