"""_library: finding and loading libcagefree, and declaring what this package calls.

The library is looked for in this order, the first found being loaded:

1. ``$CAGEFREE_LIB``, when set: the caller's explicit choice, and the only
   place then tried (a wrong path is an error, never a silent fallback);
2. the copy bundled in this package when it was built (``pip install``):
   the library the package was built and tested with;
3. the source tree's ``lib/`` (this package sits in examples/python), for
   use straight from a checkout after ``make``;
4. ``libcagefree.so.1`` on the system's library path (``make install``
   and ``ldconfig``, or ``LD_LIBRARY_PATH``): any 1.x library from 1.2 on.

Every prototype is declared in one table, and the layouts of the structs
the package shares with the library are read from the library
(cf_struct_field), not copied here.
"""

from __future__ import annotations

import ctypes
import os
from typing import Any

MAJOR = 1  # the ABI this package was written for
MINOR = 2  # the oldest library with every function declared below
SONAME = "libcagefree.so.%d" % MAJOR

_HERE = os.path.dirname(os.path.abspath(__file__))
_BUNDLED = os.path.join(_HERE, SONAME)
_SOURCE_TREE = os.path.normpath(os.path.join(_HERE, "..", "..", "..", "lib", SONAME))

_REMEDY = ("set CAGEFREE_LIB to the path of %s, build it (make, in the libcagefree source "
           "tree), install it (make install, then ldconfig), or install this package "
           "(pip install --no-build-isolation ./examples/python), which bundles it" % SONAME)


def _candidates() -> list[str]:
    """The places to load the library from, in the order of the module's docstring."""
    env = os.environ.get("CAGEFREE_LIB")
    if env:
        return [env]
    return [path for path in (_BUNDLED, _SOURCE_TREE) if os.path.exists(path)] + [SONAME]


def _load() -> tuple[ctypes.CDLL, str]:
    """The library and where it was found, or an ImportError that says what was
    tried and how to give the package a library."""
    tried = []
    for path in _candidates():
        try:
            return ctypes.CDLL(path), path
        except OSError as err:
            tried.append(str(err))
    where = "CAGEFREE_LIB=%s" % os.environ["CAGEFREE_LIB"] if os.environ.get("CAGEFREE_LIB") \
        else "%s (not bundled), %s (not built) and the system's library path" % (
            _BUNDLED, _SOURCE_TREE)
    raise ImportError("cagefree: cannot load libcagefree from %s (%s): %s"
                      % (where, "; ".join(tried), _REMEDY))


lib, LIBRARY = _load()

_D, _I, _V, _S = ctypes.c_double, ctypes.c_int, ctypes.c_void_p, ctypes.c_size_t
_STR = ctypes.c_char_p
_P = ctypes.POINTER
EVENT_FN = ctypes.CFUNCTYPE(_I, _V, _V)


def _check_version() -> str:
    """The library's version, refused unless it has this package's ABI."""
    lib.cf_version_number.restype, lib.cf_version_number.argtypes = _I, []
    lib.cf_version_string.restype, lib.cf_version_string.argtypes = _STR, []
    number, version = lib.cf_version_number(), lib.cf_version_string().decode()
    if number // 10000 != MAJOR or number // 100 % 100 < MINOR:
        raise ImportError("cagefree: %s is libcagefree %s; this package needs %d.%d or a "
                          "later %d.x: %s" % (LIBRARY, version, MAJOR, MINOR, MAJOR, _REMEDY))
    return version


VERSION = _check_version()

# Every function of the library, in one place (the version's two again):
# name -> (restype, argtypes).
_PROTOTYPES = {
    "cf_strerror": (_STR, [_I]),
    "cf_status_name": (_STR, [_I]),
    "cf_version_number": (_I, []),
    "cf_version_string": (_STR, []),
    "cf_struct_size": (_S, [_I]),
    "cf_struct_field": (_I, [_I, _I, _P(_STR), _P(_S), _P(_I)]),
    "cf_bearing_create": (_I, [_P(_V)]),
    "cf_bearing_def_init": (_I, [_V]),
    "cf_bearing_def_set": (_I, [_V, _I, _D]),
    "cf_bearing_def_get": (_I, [_V, _I, _P(_D)]),
    "cf_bearing_def_check": (_I, [_V, _P(_I), _P(_STR)]),
    "cf_bearing_create_from": (_I, [_V, _P(_V)]),
    "cf_bearing_get_def": (_I, [_V, _V]),
    "cf_bearing_set_def": (_I, [_V, _V, _P(_I), _P(_STR)]),
    "cf_bearing_set_recess_table": (_I, [_V, _S, _P(_D), _P(_D)]),
    "cf_bearing_check_recess_table": (_I, [_V, _S, _P(_D), _P(_D), _P(_I), _P(_STR)]),
    "cf_bearing_get_recess_table": (_I, [_V, _S, _P(_D), _P(_D), _P(_S)]),
    "cf_bearing_clone": (_I, [_V, _P(_V)]),
    "cf_bearing_free": (None, [_V]),
    "cf_bearing_set": (_I, [_V, _I, _D]),
    "cf_bearing_get": (_I, [_V, _I, _P(_D)]),
    "cf_param_count": (_I, []),
    "cf_param_name": (_STR, [_I]),
    "cf_param_unit": (_STR, [_I]),
    "cf_param_from_name": (_I, [_STR, _P(_I)]),
    "cf_param_bounds": (_I, [_I, _P(_D), _P(_D)]),
    "cf_param_default": (_I, [_I, _P(_D)]),
    "cf_geom_span_angles": (_I, [_V, _P(_D), _P(_D)]),
    "cf_geom_boundaries": (_I, [_V, _P(_D)]),
    "cf_geom_region": (_I, [_V, _D, _P(_I)]),
    "cf_geom_recess_position": (_I, [_V, _D, _P(_D)]),
    "cf_geom_recess_half_width": (_I, [_V, _D, _P(_D)]),
    "cf_geom_edge_offset": (_I, [_V, _D, _P(_D)]),
    "cf_geom_sink_at_offset": (_I, [_V, _D, _P(_D)]),
    "cf_geom_sink": (_I, [_V, _D, _P(_D)]),
    "cf_geom_rolling_radius": (_I, [_V, _D, _P(_D)]),
    "cf_geom_ball_speed": (_I, [_V, _D, _D, _P(_D)]),
    "cf_geom_speed_difference": (_I, [_V, _D, _P(_D)]),
    "cf_geom_discrete_spacing": (_I, [_V, _P(_D)]),
    "cf_geom_free_gap": (_I, [_V, _P(_D)]),
    "cf_geom_discrete_failure": (_I, [_V, _P(_I)]),
    "cf_geom_critical_damage_width": (_I, [_V, _P(_D)]),
    "cf_geom_frequency": (_I, [_V, _I, _D, _P(_D)]),
    "cf_collision_constant": (_D, []),
    "cf_collision_stiffness": (_I, [_V, _P(_D)]),
    "cf_collision_impact": (_I, [_V, _D, _D, _D, _V]),
    "cf_collision_inner_ring_load": (_I, [_V, _D, _D, _D, _D, _D, _P(_D)]),
    "cf_ellint_k": (_I, [_D, _P(_D)]),
    "cf_ellint_e": (_I, [_D, _P(_D)]),
    "cf_hertz_contact": (_I, [_D] * 8 + [_I, _V]),
    "cf_stiffness_inner": (_I, [_V, _P(_D)]),
    "cf_stiffness_outer": (_I, [_V, _P(_D)]),
    "cf_stiffness_edge": (_I, [_V, _P(_D)]),
    "cf_stiffness_edge_equivalent": (_I, [_V, _D, _P(_D)]),
    "cf_stiffness_series": (_I, [_D, _D, _P(_D)]),
    "cf_stiffness_at": (_I, [_V, _D, _P(_D)]),
    "cf_sim_create": (_I, [_V, _P(_V)]),
    "cf_sim_def_init": (_I, [_V]),
    "cf_sim_def_set": (_I, [_V, _I, _D]),
    "cf_sim_def_get": (_I, [_V, _I, _P(_D)]),
    "cf_sim_def_check": (_I, [_V, _P(_I)]),
    "cf_sim_create_from": (_I, [_V, _V, _P(_V)]),
    "cf_sim_get_def": (_I, [_V, _V]),
    "cf_sim_free": (None, [_V]),
    "cf_sim_set": (_I, [_V, _I, _D]),
    "cf_sim_get": (_I, [_V, _I, _P(_D)]),
    "cf_sim_option_count": (_I, []),
    "cf_sim_option_name": (_STR, [_I]),
    "cf_sim_option_unit": (_STR, [_I]),
    "cf_sim_option_from_name": (_I, [_STR, _P(_I)]),
    "cf_sim_option_bounds": (_I, [_I, _P(_D), _P(_D)]),
    "cf_sim_option_default": (_I, [_I, _P(_D)]),
    "cf_sim_place_ball": (_I, [_V, _I, _D, _D]),
    "cf_sim_place_balls": (_I, [_V, _I, _P(_D), _P(_D)]),
    "cf_sim_set_event_callback": (_I, [_V, EVENT_FN, _V]),
    "cf_sim_advance": (_I, [_V, _D]),
    "cf_sim_record": (_I, [_V, _D, _D, _P(_D), _S, _P(_S)]),
    "cf_sim_record_measured": (_I, [_V, _D, _D, _P(_D), _S, _P(_S)]),
    "cf_sim_ball": (_I, [_V, _I, _I, _P(_D)]),
    "cf_sim_ring": (_I, [_V, _P(_D)]),
    "cf_sim_stat": (_I, [_V, _I, _P(_D)]),
    "cf_sim_equilibrium": (_I, [_V, _P(_D)]),
    "cf_sim_static": (_I, [_V, _V, _P(_D)]),
    "cf_sim_ring_tilts": (_I, [_V, _P(_D)]),
    "cf_fft_create": (_I, [_S, _P(_V)]),
    "cf_fft_free": (None, [_V]),
    "cf_fft_length": (_I, [_V, _P(_S)]),
    "cf_fft_forward": (_I, [_V, _P(_D), _S, _P(_D), _S]),
    "cf_fft_inverse": (_I, [_V, _P(_D), _S, _P(_D), _S]),
    "cf_window_fill": (_I, [_I, _P(_D), _S]),
    "cf_window_coherent_gain": (_I, [_I, _S, _P(_D)]),
    "cf_spectrum_frequencies": (_I, [_S, _D, _P(_D), _S]),
    "cf_spectrum_amplitude": (_I, [_V, _P(_D), _S, _I, _P(_D), _S]),
    "cf_signal_envelope": (_I, [_V, _P(_D), _S, _P(_D), _S]),
    "cf_spectrum_envelope": (_I, [_V, _P(_D), _S, _I, _P(_D), _S]),
    "cf_signal_statistics": (_I, [_P(_D), _S, _V]),
    "cf_poincare_section": (_I, [_P(_D), _P(_D), _P(_D), _S, _D, _D, _P(_D), _P(_D), _S,
                                 _P(_S)]),
    "cf_chaos_zero_one": (_I, [_P(_D), _S, _S, ctypes.c_uint64, _P(_D), _S, _P(_D)]),
    "cf_chaos_lyapunov": (_I, [_P(_D), _S, _V, _P(_D), _S, _P(_D)]),
}

for _name, (_res, _args) in _PROTOTYPES.items():
    _fn = getattr(lib, _name)
    _fn.restype, _fn.argtypes = _res, _args


def text(value: bytes | None) -> str:
    """A string the library returned (a NULL one as '')."""
    return value.decode() if value else ""


def strerror(code: int) -> str:
    """cf_strerror's English sentence for a cf_status."""
    return text(lib.cf_strerror(code))


def status_name(code: int) -> str:
    """cf_status_name's name of a cf_status (CF_EDOM ...), '' for none."""
    return text(lib.cf_status_name(code))


# ---- structs: their layout comes from the library --------------------------

_STRUCT_IDS = {"impact": 0, "hertz": 1, "event": 2, "signal_stats": 3,
               "lyapunov_params": 4, "bearing_def": 5, "sim_def": 6, "static": 7}
_FIELD_TYPES = (_S, _I, _D)


def _struct_class(which: str) -> type[ctypes.Structure]:
    """A ctypes mirror of cf_<which>, field by field as the library describes
    it, checked to lie where the library's own struct lies."""
    sid = _STRUCT_IDS[which]
    fields, index = [], 0
    name, offset, kind = _STR(), _S(), _I()
    while lib.cf_struct_field(sid, index, ctypes.byref(name), ctypes.byref(offset),
                              ctypes.byref(kind)) == 0:
        fields.append((text(name.value), _FIELD_TYPES[kind.value], offset.value))
        index += 1
    cls = type("cf_" + which, (ctypes.Structure,),
               {"_fields_": [(n, t) for n, t, _ in fields]})
    for n, _, off in fields:  # ctypes lays C structs out as C does; prove it
        if getattr(cls, n).offset != off:
            raise ImportError("cf_%s.%s: offset %d here, %d in the library"
                              % (which, n, getattr(cls, n).offset, off))
    if ctypes.sizeof(cls) != lib.cf_struct_size(sid):
        raise ImportError("cf_%s: size differs from the library's" % which)
    return cls


Impact, Hertz, Event, Stats, LyapunovParams, BearingDef, SimDef, Static = (
    _struct_class(w) for w in _STRUCT_IDS)


def sized(cls: type[ctypes.Structure]) -> ctypes.Structure:
    """A zeroed instance of a size-prefixed struct, its size set."""
    s = cls()
    s.size = ctypes.sizeof(cls)
    return s


def as_dict(s: ctypes.Structure) -> dict[str, Any]:
    """A struct's fields but its size, by name."""
    return {n: getattr(s, n) for n, _ in s._fields_ if n != "size"}

