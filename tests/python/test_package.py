"""Tests of the cagefree package's own surface (examples/python/cagefree):
its version, docstrings and type hints, reprs, errors, whole numbers,
named samples, progress callbacks and where it finds the library.

Run: python3 -m unittest discover -s tests/python  (make check does).
The numpy and pandas tests are skipped without them; the package's
fallback without numpy is run in a child interpreter that cannot import it.
"""

import ctypes
import inspect
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
PACKAGE_DIR = os.path.join(ROOT, "examples", "python")
sys.path.insert(0, PACKAGE_DIR)

import cagefree  # noqa: E402
from cagefree import _library  # noqa: E402  (the C calls a test makes itself)

try:
    import numpy
except ImportError:
    numpy = None
try:
    import pandas
except ImportError:
    pandas = None

SONAME = "libcagefree.so.1"


def header_version():
    """MAJOR.MINOR.PATCH as core.h defines it, read independently of the package."""
    with open(os.path.join(ROOT, "include", "cagefree", "core.h")) as f:
        text = f.read()
    return ".".join(re.search(r"#define CF_VERSION_%s (\d+)" % part, text).group(1)
                    for part in ("MAJOR", "MINOR", "PATCH"))


def run_python(code, env=None, cwd=None):
    """Run code in a child interpreter; (returncode, stdout, stderr)."""
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                       env=env, cwd=cwd)
    return p.returncode, p.stdout, p.stderr


def environment(**changes):
    """os.environ without CAGEFREE_LIB, with `changes` (None removes a variable)."""
    env = {k: v for k, v in os.environ.items() if k != "CAGEFREE_LIB"}
    for name, value in changes.items():
        if value is None:
            env.pop(name, None)
        else:
            env[name] = value
    return env


class TestVersion(unittest.TestCase):
    def test_version_is_the_librarys(self):
        self.assertEqual(cagefree.__version__, header_version())
        self.assertEqual(cagefree.__version__, cagefree.VERSION)
        self.assertEqual(cagefree.__version__, _library.lib.cf_version_string().decode())


def public_callables():
    """(qualified name, object) of every public function, class and method."""
    for name in cagefree.__all__:
        obj = getattr(cagefree, name)
        if inspect.isfunction(obj):
            yield name, obj
        elif inspect.isclass(obj):
            yield name, obj
            for attr, member in vars(obj).items():
                if attr.startswith("_") and attr not in ("__init__", "__repr__", "__getitem__",
                                                         "__setitem__", "__getattr__"):
                    continue
                if isinstance(member, property):
                    member = member.fget
                if inspect.isfunction(member):
                    yield "%s.%s" % (name, attr), member


class TestDocumented(unittest.TestCase):
    def test_every_public_callable_has_a_docstring(self):
        missing = [n for n, obj in public_callables() if not (obj.__doc__ or "").strip()]
        self.assertEqual(missing, [])
        for cls in (cagefree.Bearing, cagefree.Simulation, cagefree.Samples, cagefree.FFT):
            for attr in ("close", "__enter__", "__exit__"):
                if hasattr(cls, attr):
                    self.assertTrue(getattr(cls, attr).__doc__, "%s.%s" % (cls.__name__, attr))

    def test_every_public_callable_has_type_hints(self):
        untyped = []
        for name, obj in public_callables():
            if inspect.isclass(obj):
                continue
            sig = inspect.signature(obj)
            params = [p for p in sig.parameters.values() if p.name != "self"]
            if sig.return_annotation is inspect.Signature.empty or any(
                    p.annotation is inspect.Parameter.empty for p in params):
                untyped.append(name)
        self.assertEqual(untyped, [])

    def test_all_names_exist_and_the_package_is_typed(self):
        for name in cagefree.__all__:
            self.assertTrue(hasattr(cagefree, name), name)
        self.assertTrue(os.path.exists(os.path.join(PACKAGE_DIR, "cagefree", "py.typed")))


class TestRepr(unittest.TestCase):
    def test_bearing_repr_makes_the_same_bearing(self):
        with cagefree.Bearing() as b:
            self.assertEqual(repr(b), "Bearing()")
        with cagefree.Bearing(ball_count=14, damage_width=3e-4) as b:
            self.assertEqual(repr(b), "Bearing(ball_count=14, damage_width=0.0003)")
            with eval(repr(b), {"Bearing": cagefree.Bearing}) as again:
                self.assertEqual(again.params(), b.params())
        self.assertEqual(repr(b), "<closed Bearing>")

    def test_simulation_repr_names_bearing_options_and_time(self):
        with cagefree.Bearing(ball_count=14) as b, \
                cagefree.Simulation(b, integrator="rk4", radial_load=800) as s:
            self.assertEqual(repr(s), "<Simulation(Bearing(ball_count=14), radial_load=800, "
                                      "integrator='rk4') at t = 0 s>")
            s.advance(0.002)
            self.assertTrue(repr(s).endswith("at t = 0.002 s>"), repr(s))
        self.assertEqual(repr(s), "<closed Simulation>")


class TestWholeNumbers(unittest.TestCase):
    def test_whole_number_parameters_options_and_counters_are_ints(self):
        with cagefree.Bearing() as b, cagefree.Simulation(b) as s:
            self.assertIs(type(b["ball_count"]), int)
            self.assertEqual(b["ball_count"], 10)
            self.assertIs(type(b.params()["recess_shape"]), int)
            self.assertIs(type(b["pitch_diameter"]), float)
            self.assertIs(type(s["integrator"]), int)
            options = s.options()
            for name in ("integrator", "ball_start", "contact_model", "locate_events",
                         "start_at_equilibrium", "ring_tilts", "centrifugal"):
                self.assertIs(type(options[name]), int, name)
            self.assertIs(type(options["shaft_speed"]), float)
            s.advance(0.001)
            self.assertIs(type(s.stat("steps")), int)
            self.assertIs(type(s.stat("time")), float)
            self.assertIs(type(s.ball_count), int)


class TestErrors(unittest.TestCase):
    """Each error is a ValueError whose message says what is allowed; no
    message is ctypes', numpy's or a tuple's."""

    LEAKS = ("ctypes", "tuple.index", "convert", "argument 2", "wrong type", "NULL pointer")

    def refusal(self, cls, fn, *args, **kwargs):
        """The message of the error of class cls that fn(*args, **kwargs) raises."""
        with self.assertRaises(cls) as ctx:
            fn(*args, **kwargs)
        text = str(ctx.exception)
        for leak in self.LEAKS:
            self.assertNotIn(leak, text)
        return text

    def test_hierarchy(self):
        for cls in (cagefree.OutOfRangeError, cagefree.InfeasibleError,
                    cagefree.NoSolutionError, cagefree.SimulationError,
                    cagefree.ArgumentTypeError):
            self.assertTrue(issubclass(cls, cagefree.CagefreeError))
        self.assertTrue(issubclass(cagefree.CagefreeError, ValueError))
        self.assertTrue(issubclass(cagefree.ArgumentTypeError, TypeError))

    def test_the_issues_findings(self):
        with cagefree.Bearing() as b, cagefree.Simulation(b) as s:
            text = self.refusal(cagefree.CagefreeError, s.record, math.nan, 20000)
            self.assertIn("t_end = nan: a finite number is needed", text)
            text = self.refusal(cagefree.CagefreeError, s.stat, "bogus")
            self.assertIn("'time', 'steps'", text)
            text = self.refusal(cagefree.CagefreeError, cagefree.Simulation, b,
                                integrator="rk5")
            self.assertIn("integrator = 'rk5'", text)
            self.assertIn("'rk4' (0), 'dopri5' (1), 'ros34pw2' (2)", text)

    def test_ranges_come_from_the_library(self):
        lo, hi, unit = cagefree.param_range("ball_count")
        text = self.refusal(cagefree.OutOfRangeError, cagefree.Bearing, ball_count=9.5)
        self.assertIn("ball_count = 9.5: allowed range [%d, %d]" % (lo, hi), text)
        self.assertIn("whole numbers only", text)
        lo, hi, unit = cagefree.option_range("damping")
        text = self.refusal(cagefree.OutOfRangeError, cagefree.Simulation,
                            cagefree.Bearing(), damping=-1.0)
        self.assertEqual((lo, hi), (0, 1e7))  # printed as Python reads them back, no .0
        self.assertIn("damping = -1: allowed range [0, 10000000] %s" % unit, text)

    def test_names_and_words(self):
        text = self.refusal(cagefree.CagefreeError, cagefree.Bearing, ball_cout=12)
        self.assertIn("did you mean 'ball_count'?", text)
        self.assertIn(", ".join(cagefree.param_names()), text)
        with cagefree.Bearing() as b:
            self.refusal(cagefree.CagefreeError, b.__getitem__, "bogus")
            text = self.refusal(cagefree.CagefreeError, b.frequency, "bpf0", 100.0)
            self.assertIn("'ftf', 'bpfo', 'bpfi', 'bsf'", text)
            text = self.refusal(cagefree.CagefreeError, b.stiffness, "edge_equivalent")
            self.assertIn("offset", text)
            with cagefree.FFT(8) as plan:
                text = self.refusal(cagefree.CagefreeError, plan.amplitude, [0.0] * 8,
                                    "hamming")
                self.assertIn("'rectangular', 'hann'", text)

    def test_wrong_types(self):
        with cagefree.Bearing() as b:
            for fn, args, kwargs in ((cagefree.Bearing, (), {"ball_count": [10]}),
                                     (b.sink, ("1.5",), {}),
                                     (cagefree.Simulation, ("not a bearing",), {}),
                                     (cagefree.statistics, ("123",), {}),
                                     (cagefree.statistics, ([1.0, "2"],), {})):
                with self.subTest(fn=fn.__name__, args=args):
                    self.refusal(TypeError, fn, *args, **kwargs)
                    self.refusal(cagefree.ArgumentTypeError, fn, *args, **kwargs)

    def test_arguments_out_of_range_say_what_is_allowed(self):
        with cagefree.Bearing() as b, cagefree.Simulation(b) as s:
            n = s.ball_count
            text = self.refusal(cagefree.OutOfRangeError, s.ball, n, "angle")
            self.assertIn("ball = %d: allowed: a whole number in [0, %d]" % (n, n - 1), text)
            s.advance(0.001)
            text = self.refusal(cagefree.OutOfRangeError, s.advance, 0.0005)
            self.assertIn("a time >= the current 0.001 s", text)
            text = self.refusal(cagefree.OutOfRangeError, s.record, 0.01, 0.0)
            self.assertIn("fs = 0: allowed: a finite rate > 0 Hz", text)
            text = self.refusal(cagefree.OutOfRangeError, b.impact, 0.1, 1.0, 0.0)
            self.assertIn("mu = 0: allowed: > 0", text)
            text = self.refusal(cagefree.OutOfRangeError, b.sink_at_offset, 1.0)
            self.assertIn("[0, %r) m" % (b["ball_diameter"] / 2), text)
        text = self.refusal(cagefree.OutOfRangeError, cagefree.FFT, 0)
        self.assertIn("n = 0: allowed: a whole number >= 1", text)
        text = self.refusal(cagefree.OutOfRangeError, cagefree.ellint_k, 1.0)
        self.assertIn("[0, 1)", text)
        text = self.refusal(cagefree.CagefreeError, cagefree.statistics, [1.0, math.inf])
        self.assertIn("x[1] = inf: a finite number is needed", text)

    def test_failures_by_kind(self):
        with self.assertRaises(cagefree.InfeasibleError):
            cagefree.Bearing(outer_diameter=0.05, pitch_diameter=0.065)
        with cagefree.Bearing() as b:
            with self.assertRaises(cagefree.NoSolutionError):
                cagefree.Simulation(b, ball_start="bunched", bunch_angle=0.5 * math.pi,
                                    contact_model="fixed_angle")
            with cagefree.Simulation(b) as s:
                s.on_event(lambda e: e["type"] == "recess_enter")
                with self.assertRaises(cagefree.SimulationError) as ctx:
                    s.record(0.05, 10000)
                self.assertEqual(ctx.exception.code, -9)  # CF_ESTOPPED
                self.assertGreater(len(ctx.exception.samples), 0)

    def test_an_event_callbacks_exception_stops_the_run_and_is_raised(self):
        class Boom(Exception):
            pass

        def fail(event):
            raise Boom(event["type"])

        with cagefree.Bearing() as b, cagefree.Simulation(b) as s:
            s.on_event(fail)
            with self.assertRaises(Boom):
                s.advance(0.05)
            stopped = s.stat("time")
            self.assertLess(stopped, 0.05)
            s.on_event(None)
            s.advance(0.05)  # and the run goes on from there
            self.assertEqual(s.stat("time"), 0.05)


def one_call_record(t_end, fs):
    """The samples of one cf_sim_record call over the whole run, made here
    with ctypes as a C caller makes it, as a list of tuples."""
    n = math.floor(t_end * fs) + 2
    buf, written = (ctypes.c_double * (10 * n))(), ctypes.c_size_t()
    with cagefree.Bearing() as b, cagefree.Simulation(b) as s:
        rc = _library.lib.cf_sim_record(s._p, t_end, fs, buf, n, ctypes.byref(written))
    assert rc == 0, rc
    return [tuple(buf[10 * k:10 * k + 10]) for k in range(written.value)]


class TestProgressAndChunks(unittest.TestCase):
    """A run split into calls gives bitwise the samples of one call
    (simulation.h); progress callbacks come between the calls."""

    T, FS = 0.3, 20000.0  # 6001 samples: six chunks of 1024 and a part

    @classmethod
    def setUpClass(cls):
        cls.whole = one_call_record(cls.T, cls.FS)

    def test_record_with_progress_is_one_call(self):
        calls = []
        with cagefree.Bearing() as b, cagefree.Simulation(b) as s:
            rows = s.record(self.T, self.FS, progress=lambda t, end: calls.append((t, end)))
        self.assertEqual(len(rows), 6001)
        self.assertEqual([tuple(r) for r in rows], self.whole)
        self.assertEqual(len(calls), math.ceil(6001 / 1024))
        self.assertEqual(calls[-1], (self.T, self.T))
        times = [t for t, _ in calls]
        self.assertEqual(times, sorted(set(times)))
        # each call stands at the last sample of a chunk of 1024
        self.assertEqual(times[0], self.whole[1023][0])

    def test_record_balls_with_progress_is_one_call(self):
        """record_balls records a sample a call: the same samples, and the
        progress still every 1024 samples and at the end."""
        calls = []
        with cagefree.Bearing() as b, cagefree.Simulation(b) as s:
            got = s.record_balls(self.T, self.FS, progress=lambda t, end: calls.append((t, end)))
        self.assertEqual([tuple(r) for r in got.ring], self.whole)
        self.assertEqual(len(calls), math.ceil(6001 / 1024))
        self.assertEqual(calls[0][0], self.whole[1023][0])
        self.assertEqual(calls[-1], (self.T, self.T))
        self.assertEqual(got.gap.shape, (6001, 10))

    def test_records_in_pieces_are_one_call(self):
        with cagefree.Bearing() as b, cagefree.Simulation(b) as s:
            rows = []
            for t_end in (0.0123, 0.05, 0.05, 0.1999, 0.2, self.T):
                rows += [tuple(r) for r in s.record(t_end, self.FS)]
        self.assertEqual(rows, self.whole)

    def test_advance_in_chunks_is_one_call(self):
        """advance with progress (ten calls of 0.01 s) leaves the run where one
        cf_sim_advance call does, and the records after it are the same."""
        calls, states, records = [], [], []
        with cagefree.Bearing() as b:
            for chunked in (True, False):
                with cagefree.Simulation(b) as s:
                    if chunked:
                        s.advance(0.1, progress=lambda t, end: calls.append((t, end)))
                    else:
                        self.assertEqual(_library.lib.cf_sim_advance(s._p, 0.1), 0)
                    states.append((s.ring(), s.balls("angle"), s.balls("speed"), s.stats()))
                    records.append([tuple(r) for r in s.record(self.T, self.FS)])
        self.assertEqual([t for t, _ in calls], [0.01 * k for k in range(1, 11)])
        self.assertEqual(calls[-1], (0.1, 0.1))
        self.assertEqual(states[0], states[1])
        self.assertEqual(records[0], records[1])
        # 0.1 + k / fs up to 0.3: 4001 samples, or 4000 when the last time rounds past 0.3
        self.assertIn(len(records[0]), (4000, 4001))

    def test_progress_raising_stops_the_run(self):
        class Enough(Exception):
            pass

        def stop(t, end):
            if t > 0.05:
                raise Enough()

        with cagefree.Bearing() as b, cagefree.Simulation(b) as s:
            with self.assertRaises(Enough):
                s.record(self.T, self.FS, progress=stop)
            self.assertLess(s.stat("time"), self.T)
            with self.assertRaises(cagefree.ArgumentTypeError):
                s.advance(self.T, progress="not a function")


class TestSamples(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        with cagefree.Bearing() as b, cagefree.Simulation(b) as s:
            cls.s = s.record(0.01, 10000)

    def test_fields_by_name_and_rows(self):
        s = self.s
        self.assertEqual(len(s), 101)
        self.assertEqual(cagefree.SAMPLE_FIELDS, tuple(cagefree.SAMPLE_UNITS))
        self.assertEqual(cagefree.SAMPLE_UNITS["ay"], "m/s^2")
        for k, name in enumerate(cagefree.SAMPLE_FIELDS):
            self.assertEqual(list(s[name]), [row[k] for row in s], name)
            self.assertEqual(list(getattr(s, name)), list(s[name]), name)
        self.assertEqual(s[-1][0], 0.01)
        self.assertEqual(len(s[10:20]), 10)
        self.assertIsInstance(s[10:20], cagefree.Samples)
        self.assertEqual(s[10:20].t[0], s.t[10])
        with self.assertRaises(AttributeError) as ctx:
            s.a_y
        self.assertIn("ay", str(ctx.exception))
        with self.assertRaises(KeyError):
            s["a_y"]
        self.assertIn("101", repr(s))

    @unittest.skipUnless(numpy, "numpy is not installed")
    def test_numpy_views(self):
        s = self.s
        a = numpy.asarray(s)
        self.assertEqual(a.shape, (101, 10))
        self.assertIs(s.ay.base, a.base if a.base is not None else a)  # a view, no copy
        self.assertTrue(numpy.array_equal(s[:, 8], s.ay))
        r = s.to_records()
        self.assertEqual(r.dtype.names, cagefree.SAMPLE_FIELDS)
        self.assertTrue(numpy.array_equal(r["ay"], s.ay))
        self.assertTrue(numpy.shares_memory(r, a))

    @unittest.skipUnless(pandas, "pandas is not installed (Debian: python3-pandas)")
    def test_to_dataframe(self):
        df = self.s.to_dataframe()
        self.assertEqual(list(df.columns), list(cagefree.SAMPLE_FIELDS))
        self.assertEqual(len(df), 101)
        self.assertEqual(list(df["ay"]), list(self.s.ay))

    def test_without_numpy(self):
        """The same fields, as lists and tuples, in an interpreter where numpy
        cannot be imported; to_dataframe then says what it needs."""
        code = ("import sys; sys.modules['numpy'] = None; sys.path.insert(0, %r)\n"
                "import cagefree\n"
                "s = cagefree.Simulation(cagefree.Bearing()).record(0.01, 10000)\n"
                "assert isinstance(s.ay, list) and s.ay == [r[8] for r in s], s.ay\n"
                "assert s['t'][-1] == 0.01 and isinstance(s[0], tuple)\n"
                "g = cagefree.Simulation(cagefree.Bearing()).record_balls(0.01, 10000).gap\n"
                "assert isinstance(g, list) and len(g) == 101 and len(g[0]) == 10, g\n"
                "for method in (s.to_dataframe, s.to_records):\n"
                "    try:\n"
                "        method()\n"
                "    except ImportError as e:\n"
                "        print(e)\n" % PACKAGE_DIR)
        rc, out, err = run_python(code)
        self.assertEqual(rc, 0, err)
        self.assertEqual(out, "Samples.to_dataframe needs numpy (Debian: apt-get install "
                              "python3-numpy)\nSamples.to_records needs numpy (Debian: "
                              "apt-get install python3-numpy)\n")


class TestFindingTheLibrary(unittest.TestCase):
    def test_from_the_source_tree(self):
        self.assertEqual(os.path.realpath(cagefree.LIBRARY),
                         os.path.realpath(os.path.join(ROOT, "lib", SONAME)))

    def test_cagefree_lib_wins_and_a_wrong_one_says_so(self):
        missing = os.path.join(ROOT, "build", "no-such-library.so")
        rc, out, err = run_python("import sys; sys.path.insert(0, %r); import cagefree"
                                  % PACKAGE_DIR, env=environment(CAGEFREE_LIB=missing))
        self.assertNotEqual(rc, 0)
        self.assertIn("ImportError: cagefree: cannot load libcagefree from CAGEFREE_LIB=%s"
                      % missing, err)
        self.assertNotIn("OSError", err.splitlines()[-1])

    def test_a_copied_package(self):
        """A copy of the package away from the tree loads $CAGEFREE_LIB, and
        without it the system's library or fails saying how to give it one."""
        with tempfile.TemporaryDirectory() as tmp:
            shutil.copytree(os.path.join(PACKAGE_DIR, "cagefree"),
                            os.path.join(tmp, "cagefree"),
                            ignore=shutil.ignore_patterns("__pycache__", "*.so*"))
            code = "import cagefree; print(cagefree.LIBRARY, cagefree.Bearing()['ball_count'])"
            built = os.path.join(ROOT, "lib", SONAME)
            rc, out, err = run_python(code, env=environment(CAGEFREE_LIB=built), cwd=tmp)
            self.assertEqual((rc, out), (0, "%s 10\n" % built), err)
            rc, out, err = run_python(code, env=environment(LD_LIBRARY_PATH=None), cwd=tmp)
            if rc == 0:  # a libcagefree installed on this machine
                self.assertEqual(out, "%s 10\n" % SONAME)
            else:
                self.assertIn("ImportError", err)
                self.assertIn("set CAGEFREE_LIB to the path of %s" % SONAME, err)


if __name__ == "__main__":
    unittest.main(verbosity=1)
