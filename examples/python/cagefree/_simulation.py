"""_simulation: the time-domain simulation of eq 3.9 (simulation.h)."""

from __future__ import annotations

import ctypes
import math
import os
import signal
import threading
from typing import Any, Callable

from . import _library as L
from ._args import call_text, doubles, np, number, number_text, whole, word
from ._bearing import Bearing
from ._errors import EBUFSIZE, EDOM, EINVAL, ENOROOT, ESTOPPED, ArgumentTypeError, check, \
    error, out, refusal
from ._handle import Handle
from ._keys import BALL_QUANTITIES, CONTACT_MODELS, EVENT_TYPES, OPTIONS, REGIONS, STATS, Value
from ._samples import (BALL_FIELDS, BALL_KEYS, MEASURED_FIELDS, SAMPLE_FIELDS, BallSamples,
                       MeasuredSamples, Samples)

Progress = Callable[[float, float], Any]

# A long advance or record is made of short calls, so that Ctrl-C, which
# Python sees only between two C calls, stops it within a fraction of a
# second, and so that a progress function is called as it goes. The
# library's results do not depend on how a run is split into calls
# (simulation.h), so the chunks change no sample.
_CHUNK_SAMPLES = 1024  # samples per cf_sim_record call: some 10 ms of work
_CHUNK_SECONDS = 0.01  # simulated s per cf_sim_advance call: some 2 ms of work
_WIDTH = len(SAMPLE_FIELDS)
_COUNTERS = frozenset(("steps", "rejected", "rhs_evals", "events", "collisions"))
_BALL_QUANTITY = tuple(BALL_QUANTITIES[BALL_KEYS[f]] for f in BALL_FIELDS)

# The refusals of cf_sim_create_from and cf_sim_static that no option's range
# explains (each option was checked as it was set).
_NO_STATIC = (
    "the ring has no equilibrium on the balls where they stand: balls that are not "
    "under the radial load (along -y) cannot carry it; move them (first_ball_angle, "
    "bunch_angle) or change the loads")
# The options that need the groove-centre model, those of them this library has.
_GROOVE_ONLY = tuple(n for n in ("centrifugal", "gyroscopic") if n in OPTIONS.names)
_SPUN_ON_LINES = (
    "%s: the groove-centre model (contact_model='groove') is needed; on a fixed contact "
    "line a ball has no room to move in its groove")
_NO_EQUILIBRIUM = (
    "the ring has no equilibrium to start from (start_at_equilibrium = 1) on the balls "
    "as laid out: the radial load acts along -y, and balls that are not under it cannot "
    "carry it; lay them out under it (bunched: bunch_angle near 3 pi / 2) or set "
    "start_at_equilibrium=0")
_PLACED = ("the balls must go round in order (ball j+1 ahead of ball j, all within one "
           "turn) with no two overlapping, before the first advance")


class _Interruptible:
    """Within the block, SIGINT sets `stopped` instead of raising, so that
    the caller ends at a chunk boundary with everything it has; on leaving,
    the previous handler is back. Outside the main thread (where Python does
    not deliver signals) it does nothing."""

    def __enter__(self) -> _Interruptible:
        """Catch SIGINT until the block ends."""
        self.stopped = False
        self._old = None
        if threading.current_thread() is threading.main_thread():
            self._old = signal.signal(signal.SIGINT, self._on_sigint)
        return self

    def _on_sigint(self, signum: int, frame: Any) -> None:
        """Note the interrupt; the caller stops at the end of its chunk."""
        self.stopped = True

    def __exit__(self, *exc: Any) -> None:
        """Give SIGINT its previous handler back."""
        if self._old is not None:
            signal.signal(signal.SIGINT, self._old)


def _interrupted(samples: Samples | None = None) -> KeyboardInterrupt:
    """The KeyboardInterrupt a stopped call raises, with what it produced."""
    err = KeyboardInterrupt("stopped by SIGINT; the simulation stands where it stopped")
    err.samples = samples  # type: ignore[attr-defined]
    return err


def _memory_bytes() -> int:
    """This machine's physical memory, bytes (2^40 where it cannot be read)."""
    try:
        return os.sysconf("SC_PHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
    except (ValueError, OSError, AttributeError):
        return 1 << 40


def _row_pointer(buf: Any, row: int, width: int) -> Any:
    """A double * to row `row` of a sample buffer (numpy or ctypes) of `width`
    doubles a row."""
    if np is not None:
        return buf[row:].ctypes.data_as(ctypes.POINTER(ctypes.c_double))
    return ctypes.cast(ctypes.byref(buf, row * width * ctypes.sizeof(ctypes.c_double)),
                       ctypes.POINTER(ctypes.c_double))


def _callable(fn: Any, name: str, where: str) -> None:
    """Refuse a fn that is neither None nor callable."""
    if fn is not None and not callable(fn):
        raise ArgumentTypeError(EINVAL, where, "%s = %r: a function or None is needed"
                                % (name, fn))


class Simulation(Handle):
    """The simulation of eq 3.9 on a copy of `bearing`, created from a definition.

    The keywords (option names, SI units: rad/s, N, kg, N s/m, m/s, s, m)
    change the default options in a cf_sim_def, each checked on its own
    range (a refusal names the option, its range and unit; option_range
    gives them, option_names lists them); the handle is then made from it
    by cf_sim_create_from, which finds at once what a first advance would
    find wrong, such as no equilibrium to start from. integrator takes
    'rk4', 'dopri5' or 'ros34pw2', ball_start 'even' or 'bunched', contact_model
    'groove' or 'fixed_angle', as well as their numbers.

    Where the balls start: ball_start='even' (the default) spaces them
    2 pi / N apart, ball 0 at first_ball_angle (rad, default 0);
    ball_start='bunched' lays them touching, ball j+1 ahead of ball j, the
    group centred at bunch_angle (rad; options() gives the defaults). With
    start_at_equilibrium = 1 (the default) a bunched group must carry the
    radial load, which acts along -y: bunch_angle near 3 pi / 2.
    place_balls() lays out every ball itself before the first advance.

    Running: advance(t_end) and record(t_end, fs) go on from the current
    time; both take progress=fn, called as fn(t, t_end) as the run goes.
    The results do not depend on how a run is split into calls: records
    in pieces give bitwise the samples of one record.

    s[name] = value changes one option before or between advances
    (cf_sim_set); s[name] reads one (whole-number options as ints);
    options() reads them all.
    """

    def __init__(self, bearing: Bearing, **options: Any) -> None:
        """Create a simulation of (a copy of) bearing with `options` changed."""
        where = call_text("Simulation", options)
        if not isinstance(bearing, Bearing):
            raise ArgumentTypeError(EINVAL, where, "bearing = %r: a cagefree.Bearing is "
                                    "needed" % (bearing,))
        d = OPTIONS.definition(options, where)
        ptr = ctypes.c_void_p()
        rc = L.lib.cf_sim_create_from(bearing._p, ctypes.byref(d), ctypes.byref(ptr))
        if rc != 0:
            on_lines = d.contact_model == CONTACT_MODELS["fixed_angle"]
            spun = [n + "=1" for n in _GROOVE_ONLY if getattr(d, n)] if on_lines else []
            raise error(rc, where, _NO_EQUILIBRIUM if rc == ENOROOT else
                        _SPUN_ON_LINES % " and ".join(spun) if rc == EDOM and spun else None)
        self._own(ptr, L.lib.cf_sim_free)
        self._callback: Any = None  # keeps the ctypes thunk alive
        self._callback_error: BaseException | None = None
        self._ball_count = int(bearing["ball_count"])
        self._bearing_text = repr(bearing)

    def __repr__(self) -> str:
        """The bearing, the options away from their defaults and the time."""
        if self.closed:
            return "<closed Simulation>"
        d = OPTIONS.read(L.lib.cf_sim_get_def, self._p)
        return "<Simulation(%s) at t = %s s>" % (", ".join(
            [self._bearing_text] + OPTIONS.changed_text(d)), number_text(self.stat("time")))

    @property
    def ball_count(self) -> int:
        """N, the number of balls of the bearing simulated."""
        return self._ball_count

    def options(self) -> dict[str, Value]:
        """{name: value} of every option, SI, in key order (whole-number
        options, such as integrator and ball_start, as ints)."""
        return OPTIONS.values(OPTIONS.read(L.lib.cf_sim_get_def, self._p))

    def __setitem__(self, name: str, value: Any) -> None:
        """Change one option before or between advances (cf_sim_set)."""
        OPTIONS.put(L.lib.cf_sim_set, self._p, name, value, "set %s = %r" % (name, value))

    def __getitem__(self, name: str) -> Value:
        """One option's value, SI (an int for a whole-number option)."""
        where = "Simulation[%r]" % (name,)
        key = OPTIONS.key(name, where)
        return OPTIONS.value(key, out(L.lib.cf_sim_get, where, self._p, key))

    # ---- the balls' start --------------------------------------------------------

    def place_ball(self, ball: int, angle: float, speed: float) -> None:
        """Move ball (0 .. N-1) to angle (rad) with orbital speed (m/s)
        before the first advance; refused if it would then overlap a
        neighbour (to move several, use place_balls)."""
        where = "Simulation.place_ball"
        rc = L.lib.cf_sim_place_ball(self._p, whole(ball, "ball", where, 0, self._ball_count - 1),
                                     number(angle, "angle", where), number(speed, "speed", where))
        check(rc, where, "a ball may move only before the first advance, and not onto a "
                         "neighbour" if rc == EDOM else None)

    def place_balls(self, angles: Any, speeds: Any = None) -> None:
        """Place every ball at once before the first advance (cf_sim_place_balls):
        ball j at angles[j] (rad, taken modulo 2 pi) with orbital speed
        speeds[j] (m/s) or, for speeds None, the rolling speed where it
        stands. The set is checked as a whole, not ball by ball, so a rigid
        rotation of the set by more than the free gap, which place_ball
        refuses whatever the order, is allowed. It must hold one angle per
        ball, go round in ball order (ball j+1 ahead of ball j, all within
        one turn) and have no two balls overlapping; on a refusal the balls
        stay where they were."""
        where = "Simulation.place_balls"
        pa, n, _keep_a = doubles(angles, "angles", where)
        if n != self._ball_count:
            raise refusal(EDOM, where, "%d angles for %d balls" % (n, self._ball_count))
        ps, _keep_s = None, None
        if speeds is not None:
            ps, m, _keep_s = doubles(speeds, "speeds", where)
            if m != n:  # the library reads n speeds: never let it read past the end
                raise refusal(EINVAL, where, "%d speeds for %d angles" % (m, n))
        rc = L.lib.cf_sim_place_balls(self._p, n, pa, ps)
        check(rc, where, _PLACED if rc == EDOM else None)

    # ---- running ----------------------------------------------------------------------

    def on_event(self, fn: Callable[[dict[str, Any]], Any] | None) -> None:
        """Call fn(event) for every event of the run, event a dict of
        cf_event's fields: type ('collision_start', 'collision_end',
        'recess_enter', 'recess_leave'), ball, other (the ball ahead in a
        collision, else -1), time (s), speed (m/s), peak_force (N) and
        duration (s). fn returning True stops the run (a SimulationError,
        CF_ESTOPPED); an exception fn raises stops it too and is raised by
        the advance or record. None removes fn."""
        where = "Simulation.on_event"
        _callable(fn, "fn", where)
        if fn is None:
            self._callback = None
            null = L.EVENT_FN()  # type: ignore[call-overload]  # a NULL function pointer
            check(L.lib.cf_sim_set_event_callback(self._p, null, None), where)
            return
        handler = fn

        def thunk(event: Any, user: Any) -> int:
            e = L.as_dict(ctypes.cast(event, ctypes.POINTER(L.Event)).contents)
            e["type"] = EVENT_TYPES[e["type"]]
            try:
                return 1 if handler(e) else 0
            except BaseException as err:  # raised again once the library has returned
                self._callback_error = err
                return 1

        self._callback = L.EVENT_FN(thunk)
        check(L.lib.cf_sim_set_event_callback(self._p, self._callback, None), where)

    def _checked(self, rc: int, where: str, samples: Samples | None = None) -> None:
        """Raise for a run's status: the event callback's own exception, or
        the library's error carrying the samples so far."""
        err, self._callback_error = self._callback_error, None
        if err is not None and rc == ESTOPPED:
            raise err
        if rc != 0:
            failure = error(rc, where)
            failure.samples = samples
            raise failure

    def _end_time(self, t_end: Any, where: str) -> float:
        """t_end as a finite time, s, not before the current time."""
        t, x = self.stat("time"), number(t_end, "t_end", where)
        if x < t:
            raise refusal(EDOM, where, "t_end = %s: allowed: a time >= the current %s s"
                          % (number_text(x), number_text(t)))
        return x

    def advance(self, t_end: float, progress: Progress | None = None) -> None:
        """Advance to t_end (s, >= the current time) without recording.
        progress, when given, is called as progress(t, t_end) every 0.01 s
        of simulated time, the run standing at t; an exception it raises
        stops the run there and propagates. Ctrl-C stops the run within a
        fraction of a second with KeyboardInterrupt, the simulation standing
        where it stopped."""
        where = "Simulation.advance"
        t_end = self._end_time(t_end, where)
        _callable(progress, "progress", where)
        start = t = self.stat("time")
        chunks = 0
        with _Interruptible() as guard:
            while t < t_end and not guard.stopped:
                chunks += 1  # chunk ends by multiplication: no sum of roundings
                t = min(t_end, start + chunks * _CHUNK_SECONDS)
                self._checked(L.lib.cf_sim_advance(self._p, t), where)
                if progress is not None:
                    progress(t, t_end)
        if guard.stopped:
            raise _interrupted()

    def record(self, t_end: float, fs: float, progress: Progress | None = None) -> Samples:
        """Samples of the ring from now to t_end (s) at fs (Hz), on the grid
        t0 + k / fs that starts at the first record at this rate (t0 = 0
        for a run recorded from its start); successive records continue
        the same grid. The result is a Samples: s.t, s.ay or s['ay']
        (SAMPLE_UNITS give the units), rows s[k]. progress, when given, is
        called as progress(t, t_end) after every 1024 samples and at the
        end, the run standing at t; an exception it raises stops the run
        there and propagates. On a failure the error carries the samples
        produced until then as `.samples`; Ctrl-C stops the recording
        within a fraction of a second with KeyboardInterrupt, which carries
        them too."""
        where = "Simulation.record"
        n = self._samples_to(t_end, fs, where, _WIDTH)
        _callable(progress, "progress", where)
        return self._record(where, float(t_end), float(fs), n, progress, None)

    def record_measured(self, t_end: float, fs: float,
                        progress: Progress | None = None) -> MeasuredSamples:
        """record(t_end, fs, progress) with what a measurement sees beside
        the ring (cf_sim_record_measured): a MeasuredSamples, the ring's
        fields of record (bitwise the same) and the housing's hx, hy, hax,
        hay (0 for a rigid one, housing_mass = 0) and the sensor's output
        (MEASURED_UNITS), the accelerometer along y on the housing (else on
        the ring) through its mode (sensor_frequency), its anti-aliasing
        filter (antialias_order) and with its noise (sensor_noise)."""
        where = "Simulation.record_measured"
        n = self._samples_to(t_end, fs, where, len(MEASURED_FIELDS))
        _callable(progress, "progress", where)
        return self._record(where, float(t_end), float(fs), n, progress, None, measured=True)

    def record_balls(self, t_end: float, fs: float,
                     progress: Progress | None = None) -> BallSamples:
        """record(t_end, fs, progress) with every ball's state at every
        sample beside the ring's: a BallSamples, b.ring the Samples record
        would give (bitwise), b.angle, b.speed, b.spin, b.gap and b.load
        (BALL_UNITS) one row per sample and one column per ball, as the
        CLI's simulate --balls writes them. The run is recorded one sample
        a call, the simulation standing at each (which changes no sample);
        progress comes every 1024 samples. On a failure or Ctrl-C the
        exception carries the BallSamples so far as `.samples`."""
        where = "Simulation.record_balls"
        n = self._samples_to(t_end, fs, where, _WIDTH + len(BALL_FIELDS) * self._ball_count)
        _callable(progress, "progress", where)
        balls = {f: np.empty((n, self._ball_count)) if np is not None else []
                 for f in BALL_FIELDS}
        return self._record(where, float(t_end), float(fs), n, progress, balls)

    def _keep_balls(self, balls: dict[str, Any], row: int) -> None:
        """Every ball's BALL_FIELDS now into row `row` of balls."""
        v = ctypes.c_double()
        for field, q in zip(BALL_FIELDS, _BALL_QUANTITY):
            values = []
            for j in range(self._ball_count):
                check(L.lib.cf_sim_ball(self._p, j, q, ctypes.byref(v)), "Simulation.record_balls")
                values.append(v.value)
            if np is not None:
                balls[field][row] = values
            else:
                balls[field].append(values)

    def _record(self, where: str, t_end: float, fs: float, n: int, progress: Progress | None,
                balls: dict[str, Any] | None, measured: bool = False) -> Any:
        """Record up to n samples to t_end at fs; with balls (record_balls),
        one a call, each ball's state kept after it; measured: with the
        measurement's fields (record_measured)."""
        width = len(MEASURED_FIELDS) if measured else _WIDTH
        call = L.lib.cf_sim_record_measured if measured else L.lib.cf_sim_record
        buf = np.empty((n, width)) if np is not None else (ctypes.c_double * (n * width))()
        done, written, rc, shown = 0, ctypes.c_size_t(), EBUFSIZE, 0
        with _Interruptible() as guard:
            while rc == EBUFSIZE and done < n and not guard.stopped:
                chunk = 1 if balls is not None else min(_CHUNK_SAMPLES, n - done)
                rc = call(self._p, t_end, fs, _row_pointer(buf, done, width), chunk,
                          ctypes.byref(written))
                if balls is not None and written.value == 1:
                    self._keep_balls(balls, done)
                done += written.value
                if progress is not None and rc in (0, EBUFSIZE) and \
                        (done - shown >= _CHUNK_SAMPLES or rc == 0):
                    shown = done
                    progress(self.stat("time"), t_end)
        samples = _samples(buf, done, MeasuredSamples if measured else Samples)
        if balls is not None:
            samples = BallSamples(samples, {f: v[:done] for f, v in balls.items()})
        if guard.stopped and rc in (0, EBUFSIZE):
            raise _interrupted(samples)
        self._checked(rc, where, samples)
        return samples

    def _samples_to(self, t_end: Any, fs: Any, where: str, width: int) -> int:
        """The samples a record to t_end at fs can give (two to spare), checked
        before any memory is taken: a record of `width` doubles a sample
        larger than half this machine's memory is refused with the limit and
        the way round it."""
        t_end = self._end_time(t_end, where)
        rate = number(fs, "fs", where)
        if not rate > 0:
            raise refusal(EDOM, where, "fs = %s: allowed: a finite rate > 0 Hz"
                          % number_text(rate))
        n = math.floor((t_end - self.stat("time")) * rate + 1e-9) + 2
        limit = _memory_bytes() // 2 // (width * 8)
        if n > limit:
            raise refusal(EDOM, where, "%d samples of %d doubles are more than half this "
                          "machine's memory holds (%d samples): record in pieces, "
                          "successive calls continue the same grid" % (n, width, limit))
        return int(n)

    # ---- the state --------------------------------------------------------------------

    def ball(self, ball: int, quantity: str) -> float | str:
        """One ball's (0 .. N-1) quantity now: 'angle' (rad, in [0, 2 pi)),
        'speed' (orbital, m/s), 'gap' (to the ball ahead, m; negative:
        pressed), 'force' (on the inner ring, N), 'region' (a REGIONS word)
        or 'spin' (about the rolling axis, rad/s: the speed over the rolling
        radius, R on the groove, less on the recess edges)."""
        where = "Simulation.ball"
        v = out(L.lib.cf_sim_ball, where, self._p,
                whole(ball, "ball", where, 0, self._ball_count - 1),
                word(quantity, "quantity", where, BALL_QUANTITIES))
        return REGIONS[int(v)] if quantity == "region" else v

    def balls(self, quantity: str) -> list[Any]:
        """ball(j, quantity) of every ball j, as a list."""
        return [self.ball(j, quantity) for j in range(self._ball_count)]

    def ring(self) -> dict[str, float]:
        """The ring's state now: x, y, z (m), vx, vy, vz (m/s), ax, ay, az (m/s^2)."""
        values = (ctypes.c_double * 9)()
        check(L.lib.cf_sim_ring(self._p, values), "Simulation.ring")
        return dict(zip(SAMPLE_FIELDS[1:], values))

    def ring_tilts(self) -> dict[str, float]:
        """{'tilt_x', 'tilt_y' (rad), 'rate_x', 'rate_y' (rad/s)}: the ring's
        tilts, free (ring_tilts=1) or held at the misalignment."""
        values = (ctypes.c_double * 4)()
        check(L.lib.cf_sim_ring_tilts(self._p, values), "Simulation.ring_tilts")
        return dict(zip(("tilt_x", "tilt_y", "rate_x", "rate_y"), values))

    def stat(self, which: str) -> float | int:
        """A counter or summary of the run so far: 'time' (s), 'steps',
        'rejected', 'rhs_evals', 'events', 'collisions' (ints), 'min_gap'
        (the smallest ball-ball gap seen, m), or how dispersed the balls
        stay: 'first_collision' (s, -1 if none), 'collision_rate' (1/s),
        'gap_spread' (the standard deviation of the gaps, time-averaged, m)."""
        where = "Simulation.stat"
        v = out(L.lib.cf_sim_stat, where, self._p, word(which, "which", where, STATS))
        return int(v) if which in _COUNTERS else v

    def stats(self) -> dict[str, float | int]:
        """stat(s) of every s in STATS."""
        return {s: self.stat(s) for s in STATS}

    def equilibrium(self) -> tuple[float, float, float]:
        """The ring's quasi-static equilibrium (x, y, z), m, for the current
        options and ball positions."""
        xyz = (ctypes.c_double * 3)()
        rc = L.lib.cf_sim_equilibrium(self._p, xyz)
        check(rc, "Simulation.equilibrium", _NO_STATIC if rc == ENOROOT else None)
        return xyz[0], xyz[1], xyz[2]

    STATIC_COORDINATES = ("x", "y", "z", "tilt_x", "tilt_y")

    def static(self) -> dict[str, Any]:
        """The ring's static equilibrium for the current options and balls.

        A dict: x, y, z (m), tilt_x, tilt_y (rad), max_load (N),
        inner_contact_angle and outer_contact_angle (rad, of the most loaded
        ball), loaded_balls, and 'stiffness', the 5x5 matrix over
        STATIC_COORDINATES (N/m, N/rad, N m/rad) as a list of rows (a numpy
        array when numpy is there): what a rotor-dynamics model takes from
        a bearing.
        """
        result, k = L.sized(L.Static), (ctypes.c_double * 25)()
        rc = L.lib.cf_sim_static(self._p, ctypes.byref(result), k)
        check(rc, "Simulation.static", _NO_STATIC if rc == ENOROOT else None)
        d = L.as_dict(result)
        rows = [list(k[5 * i:5 * i + 5]) for i in range(5)]
        d["stiffness"] = np.array(rows) if np is not None else rows
        return d


def _samples(buf: Any, done: int, kind: type[Samples]) -> Samples:
    """The first `done` rows of a sample buffer as Samples of this kind."""
    if np is not None:
        return kind(buf[:done])
    width = len(kind.FIELDS)
    return kind([tuple(buf[k * width:(k + 1) * width]) for k in range(done)])


def option_names() -> list[str]:
    """Every simulation option's name, in key order."""
    return list(OPTIONS.names)


def option_range(name: str) -> tuple[float, float, str]:
    """(min, max, unit) a simulation option accepts."""
    return OPTIONS.range(OPTIONS.key(name, "option_range"))

