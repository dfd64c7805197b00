"""_samples: the inner ring's recorded samples, with named fields and units,
and the balls' states beside them."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, Iterator, Union

from ._args import np, number_text

if TYPE_CHECKING:
    import numpy
    import pandas  # type: ignore[import]

    Column = Union[numpy.ndarray, list[float]]

# The layout of one sample (simulation.h, CF_SAMPLE_FIELDS) and each field's SI unit.
SAMPLE_FIELDS = ("t", "x", "y", "z", "vx", "vy", "vz", "ax", "ay", "az")
SAMPLE_UNITS = {"t": "s", "x": "m", "y": "m", "z": "m", "vx": "m/s", "vy": "m/s",
                "vz": "m/s", "ax": "m/s^2", "ay": "m/s^2", "az": "m/s^2"}
# A measured sample (CF_MEASURED_FIELDS): the ring's, then the housing's and the sensor's.
MEASURED_FIELDS = SAMPLE_FIELDS + ("hx", "hy", "hax", "hay", "sensor")
MEASURED_UNITS = dict(SAMPLE_UNITS, hx="m", hy="m", hax="m/s^2", hay="m/s^2",
                      sensor="m/s^2")


class Samples:
    """Samples of the inner ring at a fixed rate, one row each:

    ====  ======  =================================================
    t     s       the sample's time, k / fs exactly
    x     m       displacement, horizontal (the radial load is -y)
    y     m       displacement, vertical
    z     m       displacement, axial
    vx    m/s     velocity, and vy, vz
    ax    m/s^2   acceleration, and ay, az
    ====  ======  =================================================

    A field by name is a column: ``s['ay']`` or ``s.ay`` (a numpy array
    with numpy, a list without). ``s[k]`` is row k (t, x, ..., az),
    ``s[i:j]`` the rows i to j-1 as Samples, ``len(s)`` the number of rows,
    and iterating gives the rows. With numpy the rows are held in one
    (n, 10) float64 array that the library filled in place:
    ``numpy.asarray(s)`` is that array, ``s[:, 8]`` indexes it as numpy
    does, ``s.to_records()`` views it as a structured array with the named
    fields, and ``s.to_dataframe()`` copies it into a pandas DataFrame
    when pandas is installed. Without numpy the rows are tuples.
    """

    FIELDS = SAMPLE_FIELDS
    UNITS = SAMPLE_UNITS

    def __init__(self, rows: Any) -> None:
        """Wrap rows: an (n, len(FIELDS)) float64 numpy array or a list of tuples
        as long."""
        self._rows = rows

    def __len__(self) -> int:
        """The number of samples."""
        return len(self._rows)

    def __iter__(self) -> Iterator[Any]:
        """The rows, first to last."""
        return iter(self._rows)

    def __getitem__(self, key: Any) -> Any:
        """A column by field name, Samples for a slice of rows, else what the
        rows give for the key (a row for an int; with numpy, any index)."""
        if isinstance(key, str):
            return self.column(key)
        if isinstance(key, slice):
            return type(self)(self._rows[key])
        return self._rows[key]

    def __getattr__(self, name: str) -> Column:
        """A column as an attribute: s.ay is s['ay']."""
        if name in self.FIELDS:
            return self.column(name)
        raise AttributeError("%r object has no attribute %r (the fields are %s)"
                             % (type(self).__name__, name, ", ".join(self.FIELDS)))

    def column(self, name: str) -> Column:
        """The values of one field, in UNITS[name]."""
        if name not in self.FIELDS:
            raise KeyError("%r: the fields are %s" % (name, ", ".join(self.FIELDS)))
        k = self.FIELDS.index(name)
        if np is not None and isinstance(self._rows, np.ndarray):
            return self._rows[:, k]
        return [row[k] for row in self._rows]

    def _array(self, what: str) -> numpy.ndarray:
        """The rows as an (n, len(FIELDS)) float64 array, for `what`, which needs numpy."""
        if np is None:
            raise ImportError("Samples.%s needs numpy (Debian: apt-get install python3-numpy)"
                              % what)
        rows = np.asarray(self._rows, dtype=np.float64).reshape(-1, len(self.FIELDS))
        return np.ascontiguousarray(rows)

    def __array__(self, dtype: Any = None, copy: Any = None) -> numpy.ndarray:
        """The (n, len(FIELDS)) float64 array of the rows (numpy.asarray(samples))."""
        rows = self._array("__array__")
        return rows if dtype is None else rows.astype(dtype)

    def to_records(self) -> numpy.ndarray:
        """The rows as a numpy structured array with the named fields, a view
        of the same memory (no copy): r['ay'], r[k]['t']."""
        rows = self._array("to_records")
        dtype = np.dtype([(name, np.float64) for name in self.FIELDS])
        return rows.view(dtype).reshape(len(rows))

    def to_dataframe(self) -> pandas.DataFrame:
        """A pandas DataFrame of the samples, one column per field (a copy).
        Raises ImportError when pandas is not installed."""
        rows = self._array("to_dataframe")
        try:
            import pandas  # type: ignore[import]
        except ImportError as err:
            raise ImportError("Samples.to_dataframe needs pandas (Debian: apt-get install "
                              "python3-pandas)") from err
        return pandas.DataFrame(rows, columns=list(self.FIELDS))

    def __repr__(self) -> str:
        """How many samples, over which times, with which fields."""
        span = " at t = %s .. %s s" % (number_text(self._rows[0][0]),
                                       number_text(self._rows[-1][0])) if len(self) else ""
        return "<%s: %d%s; fields %s>" % (type(self).__name__, len(self), span, ", ".join(
            "%s (%s)" % kv for kv in self.UNITS.items()))


class MeasuredSamples(Samples):
    """Samples of the ring with what a measurement sees beside them
    (Simulation.record_measured), the fields of Samples and then:

    ======  ======  ==============================================
    hx      m       the housing's displacement, and hy (0: rigid)
    hax     m/s^2   its acceleration, and hay
    sensor  m/s^2   the sensor's output along y, noise included
    ======  ======  ==============================================
    """

    FIELDS = MEASURED_FIELDS
    UNITS = MEASURED_UNITS


# The quantities of each ball at every sample (Simulation.record_balls), the
# cf_ball_quantity each reads, and their SI units: the columns of the CLI's
# simulate --balls, in its order.
BALL_FIELDS = ("angle", "speed", "spin", "gap", "load")
BALL_KEYS = {"angle": "angle", "speed": "speed", "spin": "spin", "gap": "gap", "load": "force"}
BALL_UNITS = {"angle": "rad", "speed": "m/s", "spin": "rad/s", "gap": "m", "load": "N"}


class BallSamples:
    """The balls' states at the samples of a record, beside the ring's:

    =====  =====  =================================================
    angle  rad    orbital angle, in [0, 2 pi)
    speed  m/s    orbital speed of the centre
    spin   rad/s  spin about the rolling axis (speed / rolling radius)
    gap    m      surface gap to the ball ahead (negative: pressed)
    load   N      contact force on the inner ring
    =====  =====  =================================================

    ``b.ring`` is the ring's Samples (what record gives), ``b.t`` their
    times, and ``b['gap']`` or ``b.gap`` one quantity: an (n, N) float64
    numpy array, row k at sample k and column j ball j (with numpy), else
    a list of n lists of N values. ``len(b)`` is the number of samples.
    """

    FIELDS = BALL_FIELDS
    UNITS = BALL_UNITS

    def __init__(self, ring: Samples, values: dict[str, Any]) -> None:
        """Wrap the ring's samples and {field: rows} of the balls."""
        self.ring = ring
        self._values = values

    def __len__(self) -> int:
        """The number of samples."""
        return len(self.ring)

    @property
    def t(self) -> Column:
        """The samples' times, s."""
        return self.ring.t

    def __getitem__(self, name: str) -> Any:
        """One quantity of every ball at every sample, in BALL_UNITS[name]."""
        if name not in BALL_FIELDS:
            raise KeyError("%r: the fields are %s" % (name, ", ".join(BALL_FIELDS)))
        return self._values[name]

    def __getattr__(self, name: str) -> Any:
        """A quantity as an attribute: b.gap is b['gap']."""
        values = self.__dict__.get("_values", {})
        if name in values:
            return values[name]
        raise AttributeError("%r object has no attribute %r (the fields are %s)"
                             % (type(self).__name__, name, ", ".join(BALL_FIELDS)))

    def __repr__(self) -> str:
        """How many samples and balls, with which fields."""
        balls = len(self._values["angle"][0]) if len(self) else 0
        return "<BallSamples: %d of %d balls; fields %s>" % (len(self), balls, ", ".join(
            "%s (%s)" % kv for kv in BALL_UNITS.items()))
