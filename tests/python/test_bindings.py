"""Tests of the cagefree package (examples/python/cagefree): every module of
the library through it, checked against the CLI's output for the same
inputs (standard library only).

Run: python3 tests/python/test_bindings.py, or all of tests/python with
python3 -m unittest discover -s tests/python (make check does).
The CLI prints round-trippable numbers, so values must agree to the last bit
unless the CLI derives them (then the tolerance says why).
"""

import itertools
import math
import os
import re
import subprocess
import sys
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..")
sys.path.insert(0, os.path.join(ROOT, "examples", "python"))

import cagefree  # noqa: E402

CLI = os.path.join(ROOT, "examples", "cagefree")


def cli(*args):
    """Run the CLI and parse its `key = value` lines into a dict."""
    out = subprocess.run([CLI, *args], check=True, capture_output=True, text=True).stdout
    pairs = (line.split(" = ", 1) for line in out.splitlines() if " = " in line)
    return {k: v for k, v in pairs}


def cli_table(flag, *args):
    """Run `simulate *args FLAG FILE`: (its summary, FILE's column names, its rows)."""
    import tempfile
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "table.csv")
        summary = cli("simulate", *args, flag, path)
        with open(path) as f:
            lines = [line.rstrip("\n") for line in f if not line.startswith("#")]
    return summary, lines[0].split(","), [[float(v) for v in ln.split(",")] for ln in lines[1:]]


def num(text):
    return float(text.split()[0])


def turn_difference(a, b):
    """a - b, rad, taken round the ring: in [-pi, pi]."""
    return math.remainder(a - b, 2 * math.pi)


def simulate_both(test, duration, bearing=None, cli_args=(), **options):
    """Simulate `duration` s with `options` (numbers) through the bindings
    and through the CLI (`simulate --set name=value` each); the two must be
    the same run: counters equal, and RMS and peak of the acceleration to
    1e-12 (the CLI sums in its own order, the signal module rescales).
    `bearing` (default: the paper's) is the one `cli_args` give the CLI.
    Returns the CLI's summary."""
    sets = [arg for kv in options.items() for arg in ("--set", "%s=%r" % kv)]
    want = cli("simulate", "--duration", repr(duration), *cli_args, *sets)
    b = bearing if bearing is not None else cagefree.Bearing()
    with cagefree.Simulation(b, **options) as s:
        rows = s.record(duration, 20000)
        test.assertEqual(len(rows), int(want["samples"]))
        for stat, key in (("steps", "steps"), ("rejected", "rejected_steps"),
                          ("rhs_evals", "rhs_evals"), ("collisions", "collisions")):
            test.assertEqual(s.stat(stat), int(want[key]), stat)
        for axis, col in (("ax", 7), ("ay", 8), ("az", 9)):
            st = cagefree.statistics([r[col] for r in rows])
            test.assertAlmostEqual(st["rms"], num(want["rms_%s_m_s2" % axis]),
                                   delta=1e-12 * st["rms"])
            test.assertAlmostEqual(st["peak"], num(want["peak_%s_m_s2" % axis]),
                                   delta=1e-12 * st["peak"])
    return want


class RangeMessages:
    """Reading the 'name = value: allowed range [min, max] unit' of an error."""

    PATTERN = re.compile(r"(\w+) = (\S+): allowed range \[(\S+), (\S+)\] (\S+)")

    def named_range(self, error, name):
        """(value, min, max, unit) the error's message gives for `name`."""
        m = self.PATTERN.search(str(error))
        self.assertIsNotNone(m, str(error))
        self.assertEqual(m.group(1), name)
        return float(m.group(2)), float(m.group(3)), float(m.group(4)), m.group(5)


class TestRecessTable(unittest.TestCase):
    """A recess outline from a table (recess_shape 3), through the bindings
    and through the CLI's --recess-table file."""

    def outline(self, b):
        """An asymmetric outline of b's recess, widest off the centre."""
        l, w = b["recess_length"] / 2, b["recess_width"] / 2
        return [-l, -0.5 * l, 0.0, 0.5 * l, l], [0.0, 0.8 * w, w * 0.9, w, 0.0]

    def test_same_bearing_as_the_cli_file(self):
        import tempfile
        with tempfile.TemporaryDirectory() as tmp, cagefree.Bearing() as b:
            x, h = self.outline(b)
            path = os.path.join(tmp, "outline.csv")
            with open(path, "w") as f:  # repr reads back as the same double
                f.write("x_m,half_width_m\n")
                f.writelines("%r,%r\n" % p for p in zip(x, h))
            b.set_recess_table(x, h)
            b["recess_shape"] = 3
            self.assertEqual(b.recess_table(), (tuple(x), tuple(h)))
            want = cli("geometry", "--recess-table", path)
            # eq 2.1 at the widest point, x = l/2: the CLI scales by 1e3 as here
            self.assertEqual(b.discrete_spacing() * 1e3, num(want["discrete_spacing_mm"]))
            simulate_both(self, 0.02, bearing=b, cli_args=("--recess-table", path))

    def test_copied_kept_and_refused(self):
        with cagefree.Bearing() as b:
            x, h = self.outline(b)
            b.set_recess_table(x, h)
            x[1] = x[3]  # the caller's list is not the bearing's table
            self.assertNotEqual(b.recess_table()[0], tuple(x))
            b["recess_shape"] = 3
            b.set(damage_width=3e-4)  # a change as a whole keeps the table
            self.assertEqual(b["recess_shape"], 3)
            with self.assertRaises(cagefree.CagefreeError) as ctx:
                b.set_recess_table(x, h)
            self.assertEqual(ctx.exception.code, -2)  # CF_EDOM
            self.assertIn("point 2: x must increase strictly", str(ctx.exception))
            with self.assertRaises(cagefree.CagefreeError) as ctx:
                b["recess_width"] = 0.5 * b["recess_width"]
            self.assertIn("half_width must not exceed recess_width / 2", str(ctx.exception))
            with self.assertRaises(cagefree.CagefreeError) as ctx:
                b.set_recess_table(x[:2], h)
            self.assertIn("2 points, half_width 5", str(ctx.exception))
        with self.assertRaises(cagefree.CagefreeError) as ctx:
            cagefree.Bearing(recess_shape=3)
        self.assertIn("set_recess_table", str(ctx.exception))


class TestBearing(unittest.TestCase, RangeMessages):
    def test_params_match_cli(self):
        with cagefree.Bearing() as b:
            listed = cli("params")
            for name, value in b.params().items():
                self.assertEqual(num(listed[name]), value, name)

    def test_set_by_keyword_and_errors(self):
        with cagefree.Bearing(ball_count=14, damage_width=0.3e-3) as b:
            self.assertEqual(b["ball_count"], 14)
            with self.assertRaises(cagefree.CagefreeError) as ctx:
                b["ball_count"] = 100  # the balls would overlap
            self.assertIn("feasible", str(ctx.exception))
            self.assertEqual(b["ball_count"], 14)  # unchanged
            with self.assertRaises(cagefree.CagefreeError):
                b["no_such_parameter"] = 1.0

    # The 209 bearing of the issue: pitch 65 mm, ball 12.7 mm, bore 45 mm,
    # outer 85 mm. On the default bearing (62 mm outside) pitch_diameter
    # alone leaves the outer ring no section, so one-at-a-time setting works
    # in some orders only.
    B209 = (("pitch_diameter", 0.065), ("ball_diameter", 0.0127),
            ("bore_diameter", 0.045), ("outer_diameter", 0.085))

    def test_209_bearing_in_every_order(self):
        defaults = cagefree.Bearing().params()
        want = dict(defaults, **dict(self.B209))
        orders = list(itertools.permutations(self.B209))
        self.assertEqual(len(orders), 24)
        for order in orders:
            with self.subTest(order=[n for n, _ in order]):
                with cagefree.Bearing(**dict(order)) as b:
                    self.assertEqual(b.params(), want)  # exactly: values are only stored
                with cagefree.Bearing() as b:  # and changing a handle as a whole
                    b.set(**dict(order))
                    self.assertEqual(b.params(), want)

    def test_one_at_a_time_is_order_dependent(self):
        with cagefree.Bearing() as b:
            with self.assertRaises(cagefree.CagefreeError) as ctx:
                b["pitch_diameter"] = 0.065
            # the library's sentence on what is allowed comes with the error
            self.assertIn("outer_diameter must exceed pitch_diameter + ball_diameter",
                          str(ctx.exception))
            self.assertEqual(b["pitch_diameter"], 0.046)

    def test_infeasible_whole_says_what_is_allowed(self):
        with self.assertRaises(cagefree.CagefreeError) as ctx:
            cagefree.Bearing(outer_diameter=0.05, pitch_diameter=0.065)
        self.assertEqual(ctx.exception.code, -3)  # CF_EINFEASIBLE
        self.assertIn("outer ring has no section", str(ctx.exception))
        with cagefree.Bearing(ball_count=14) as b:
            before = b.params()
            with self.assertRaises(cagefree.CagefreeError) as ctx:
                b.set(ball_diameter=0.02, pitch_diameter=0.065, outer_diameter=0.085)
            self.assertIn("the balls overlap", str(ctx.exception))
            self.assertEqual(b.params(), before)  # a refused set changes nothing
            self.assertGreater(b.free_gap(), 0.0)  # and the handle still works

    def test_out_of_range_names_the_field_range_and_unit(self):
        lo, hi, unit = cagefree.param_range("pitch_diameter")
        self.assertEqual(unit, "m")
        for bad in (hi * 2, -1.0):
            with self.assertRaises(cagefree.CagefreeError) as ctx:
                cagefree.Bearing(outer_diameter=0.085, pitch_diameter=bad)
            self.assertEqual(ctx.exception.code, -2)  # CF_EDOM
            self.assertEqual(self.named_range(ctx.exception, "pitch_diameter"),
                             (bad, lo, hi, "m"))
        with self.assertRaises(cagefree.CagefreeError) as ctx:
            cagefree.Bearing(ball_count=9.5)
        self.assertIn("ball_count", str(ctx.exception))
        self.assertIn("whole numbers only", str(ctx.exception))
        with self.assertRaises(cagefree.CagefreeError) as ctx:
            cagefree.Bearing(no_such_parameter=1.0)
        self.assertIn("'no_such_parameter'", str(ctx.exception))

    def test_closed_handle(self):
        b = cagefree.Bearing()
        b.close()
        with self.assertRaises(ValueError):
            b.free_gap()


class TestGeometry(unittest.TestCase):
    def test_matches_cli(self):
        sets = ["--set", "damage_width=0.0003", "--set", "ball_count=14"]
        want = cli("geometry", *sets)
        with cagefree.Bearing(damage_width=0.3e-3, ball_count=14) as b:
            th, td = b.span_angles()
            psi = b.boundaries()
            # degrees: the CLI multiplies by 180/pi, one rounding
            self.assertAlmostEqual(num(want["theta_h_deg"]), math.degrees(th), delta=1e-12)
            self.assertAlmostEqual(num(want["theta_d_deg"]), math.degrees(td), delta=1e-12)
            for k in range(4):
                self.assertAlmostEqual(num(want["psi%d_deg" % (k + 1)]),
                                       math.degrees(psi[k]), delta=1e-12)
            self.assertAlmostEqual(num(want["discrete_spacing_mm"]),
                                   b.discrete_spacing() * 1e3, delta=1e-13)
            self.assertAlmostEqual(num(want["free_gap_mm"]), b.free_gap() * 1e3, delta=1e-13)
            self.assertEqual(int(want["discrete_failure"]), int(b.discrete_failure()))
            self.assertAlmostEqual(num(want["critical_damage_width_mm"]),
                                   b.critical_damage_width() * 1e3, delta=1e-13)
            self.assertEqual(b.region(1.5 * math.pi), "recess")
            self.assertGreater(b.sink(1.5 * math.pi), 0.0)

    def test_no_critical_width(self):
        with cagefree.Bearing(ball_count=3) as b:
            self.assertIsNone(b.critical_damage_width())
            self.assertEqual(cli("geometry", "--set", "ball_count=3")[
                "critical_damage_width_mm"], "none")

    def test_frequencies_match_cli(self):
        want = cli("frequencies", "--rpm", "3000")
        with cagefree.Bearing() as b:
            for f in ("ftf", "bpfo", "bpfi", "bsf"):
                self.assertAlmostEqual(num(want[f + "_hz"]),
                                       b.frequency(f, 3000 * cagefree.RPM),
                                       delta=1e-12 * num(want[f + "_hz"]))


class TestCollisionAndStiffness(unittest.TestCase):
    def test_impact_matches_cli(self):
        want = cli("collision", "--dv", "0.2")
        with cagefree.Bearing() as b:
            spin = num(want["spin_rad_s"])
            r = b.impact(0.2, spin, 0.1)
            self.assertEqual(want["state"], r["state"])
            self.assertAlmostEqual(num(want["delta_max_um"]), r["delta_max"] * 1e6,
                                   delta=1e-12)
            self.assertAlmostEqual(num(want["contact_time_us"]), r["contact_time"] * 1e6,
                                   delta=1e-12)
            self.assertAlmostEqual(num(want["peak_force_n"]), r["peak_force"], delta=1e-12)
            self.assertEqual(num(want["time_constant"]), cagefree.collision_constant())

    def test_stiffness_matches_cli(self):
        want = cli("stiffness")
        with cagefree.Bearing() as b:
            self.assertEqual(num(want["k_inner_n_m1_5"]), b.stiffness("inner"))
            self.assertEqual(num(want["k_outer_n_m1_5"]), b.stiffness("outer"))
            self.assertEqual(num(want["k_edge_n_m1_5"]), b.stiffness("edge"))
            self.assertEqual(num(want["k_recess_n_m1_5"]),
                             b.stiffness("at", b["recess_angle"]))

    def test_hertz_struct_from_library_layout(self):
        h = cagefree.hertz_contact((200.0, 200.0), (0.0, 0.0), 2e11, 0.3, 2e11, 0.3)
        e_star = 1.0 / (2 * (1 - 0.3 ** 2) / 2e11)
        # sphere of radius 5 mm on a flat: (4/3) E* sqrt(R), exactly enough
        self.assertAlmostEqual(h["stiffness"], 4 / 3 * e_star * math.sqrt(5e-3),
                               delta=1e-12 * h["stiffness"])
        self.assertEqual(h["ellipticity"], 1.0)
        self.assertAlmostEqual(cagefree.ellint_k(0.5), 1.854074677301372, delta=1e-15)


class TestSimulation(unittest.TestCase):
    def test_record_and_events(self):
        with cagefree.Bearing() as b, cagefree.Simulation(b, integrator="rk4") as s:
            self.assertEqual(s["integrator"], 0)
            events = []
            s.on_event(lambda e: events.append(e) or False)
            rows = s.record(0.01, 10000)
            self.assertEqual(len(rows), 101)
            self.assertEqual(rows[-1][0], 0.01)
            self.assertTrue(any(e["type"] == "recess_enter" for e in events))
            self.assertGreater(s.stat("steps"), 0)
            self.assertEqual(set(s.ring()), set(cagefree.SAMPLE_FIELDS[1:]))

    def test_cli_file_equals_one_call(self):
        """The CLI records in chunks of 4096 samples; its file holds bitwise
        the samples of one record call over the whole run (simulation.h:
        the results do not depend on how a run is split into calls). The
        CSV prints every number so that it reads back as the same double."""
        import tempfile
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "ring.csv")
            subprocess.run([CLI, "simulate", "--duration", "0.3", "--out", path],
                           check=True, capture_output=True)
            with open(path) as f:
                lines = [line for line in f if not line.startswith("#")]  # the settings
                cli_rows = [tuple(float(v) for v in line.split(",")) for line in lines[1:]]
        with cagefree.Bearing() as b, cagefree.Simulation(b) as s:
            rows = [tuple(r) for r in s.record(0.3, 20000)]
        self.assertEqual(len(rows), 6001)  # more than one CLI chunk of 4096
        self.assertEqual(rows, cli_rows)

    def test_record_measured_is_the_clis_samples_file(self):
        """record_measured gives the ring's samples of record, bitwise, and
        the housing's and the sensor's columns as simulate --out writes them
        with a housing and a sensor (its numbers read back as the same
        doubles); the summary's rms of the sensor is theirs to 1e-12 (the
        same sums in the same order)."""
        opts = {"housing_mass": 5.0, "sensor_frequency": 30000.0, "antialias_order": 4,
                "sensor_noise": 0.5, "sensor_seed": 7}
        sets = [a for k, v in opts.items() for a in ("--set", "%s=%r" % (k, v))]
        summary, header, rows = cli_table("--out", "--duration", "0.02", *sets)
        with cagefree.Bearing() as b:
            with cagefree.Simulation(b, **opts) as s:
                ring = [tuple(r) for r in s.record(0.02, 20000)]
            with cagefree.Simulation(b, **opts) as s:
                got = s.record_measured(0.02, 20000)
        self.assertEqual([tuple(r[:10]) for r in got], ring)
        for field in ("hx", "hy", "hax", "hay", "sensor"):
            column = header.index(field + ("_m" if field in ("hx", "hy") else "_m_s2"))
            self.assertEqual(list(got[field]), [r[column] for r in rows], field)
        rms = math.sqrt(sum(v * v for v in got.sensor) / len(got))
        self.assertLess(abs(rms / num(summary["rms_sensor_m_s2"]) - 1), 1e-12)

    def test_record_balls_is_the_clis_balls_file(self):
        """record_balls gives the ring's samples of record, bitwise, and
        every ball's state at each sample as simulate --balls writes it
        (its numbers read back as the same doubles), and the dispersion
        measures are the summary's."""
        sets = ("--set", "ball_count=14", "--set", "damage_width=0.00059")
        summary, header, rows = cli_table("--balls", "--duration", "0.02", *sets)
        with cagefree.Bearing(ball_count=14, damage_width=0.59e-3) as b:
            with cagefree.Simulation(b) as s:
                ring = [tuple(r) for r in s.record(0.02, 20000)]
            with cagefree.Simulation(b) as s:
                got = s.record_balls(0.02, 20000)
                self.assertEqual([tuple(r) for r in got.ring], ring)
                self.assertEqual(len(got), len(rows))
                self.assertEqual(list(got.t), [r[0] for r in rows])
                for field, unit in (("angle", "rad"), ("speed", "m_s"), ("spin", "rad_s"),
                                    ("gap", "m"), ("load", "n")):
                    first = header.index("%s_0_%s" % (field, unit))
                    want = [r[first:first + 14] for r in rows]
                    self.assertEqual([list(r) for r in got[field]], want, field)
                self.assertEqual(s.stat("first_collision"), num(summary["first_collision_s"]))
                self.assertEqual(s.stat("collision_rate"), num(summary["collisions_per_s"]))
                self.assertEqual(s.stat("gap_spread") * 1e3, num(summary["gap_spread_mm"]))
            # the orbital model's spin, not a state, is the speed over the
            # rolling radius at the ball's angle
            with cagefree.Simulation(b, ball_model="orbital") as s:
                got = s.record_balls(0.02, 20000)
            for k in (0, len(got) // 2, len(got) - 1):
                for j in range(14):
                    rho = b.rolling_radius(got.angle[k][j])
                    self.assertAlmostEqual(got.spin[k][j], got.speed[k][j] / rho,
                                           delta=1e-12 * got.spin[k][j])

    def test_dispersion_of_a_bunched_start(self):
        """The balls start touching: the first collision comes at once, the
        rate is the count over the time, and the gaps spread from the start;
        an even start has no collision in 0.05 s and reads -1."""
        with cagefree.Bearing() as b:
            with cagefree.Simulation(b, ball_start="bunched") as s:
                times = []
                s.on_event(lambda e: times.append(e["time"])
                           if e["type"] == "collision_start" else None)
                s.advance(0.01)
                self.assertEqual(s.stat("first_collision"), times[0])
                self.assertEqual(s.stat("collision_rate"), len(times) / 0.01)
                self.assertGreater(s.stat("gap_spread"), 1e-3)
            with cagefree.Simulation(b) as s:
                s.advance(0.05)
                self.assertEqual(s.stat("first_collision"), -1.0)
                self.assertEqual(s.stat("collision_rate"), 0.0)

    def test_ctrl_c_stops_within_a_fraction_of_a_second(self):
        """SIGINT during a long record or advance (12 s of simulated time,
        some 2 s of work) raises KeyboardInterrupt soon after, with the
        samples recorded so far. 0.5 s allows a chunk of work (some 10 ms)
        and Python's start-up of the handler many times over."""
        import signal
        import time
        script = (
            "import sys, time; sys.path.insert(0, %r)\n"
            "import cagefree\n"
            "b = cagefree.Bearing(); s = cagefree.Simulation(b)\n"
            "print('ready', flush=True)\n"
            "try:\n"
            "    s.%s\n"
            "except KeyboardInterrupt as e:\n"
            "    n = len(e.samples) if e.samples is not None else -1\n"
            "    print('stopped', n, s.stat('time'), flush=True)\n")
        for call in ("record(12.0, 20000)", "advance(12.0)"):
            code = script % (os.path.join(ROOT, "examples", "python"), call)
            p = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True)
            self.assertEqual(p.stdout.readline().strip(), "ready")
            time.sleep(0.5)
            sent = time.monotonic()
            p.send_signal(signal.SIGINT)
            out, _ = p.communicate(timeout=30)
            waited = time.monotonic() - sent
            self.assertLess(waited, 0.5, call)
            word, n, t = out.split()
            self.assertEqual(word, "stopped")
            self.assertGreater(float(t), 0.0)
            self.assertLess(float(t), 12.0)
            if call.startswith("record"):
                # a record stops at its last sample stored: the run's time is
                # that sample's, (n - 1) / fs exactly, as the library forms it
                self.assertGreaterEqual(int(n), 1)
                self.assertEqual((int(n) - 1) / 20000, float(t))

    def test_record_size_checked_before_any_work(self):
        """A record whose samples cannot fit is refused at once with the
        limit and the way round it; NaN and the past are refused clearly."""
        with cagefree.Bearing() as b, cagefree.Simulation(b) as s:
            with self.assertRaises(cagefree.CagefreeError) as ctx:
                s.record(1e300, 20000)
            self.assertIn("record in pieces", str(ctx.exception))
            with self.assertRaises(cagefree.CagefreeError) as ctx:
                s.record(0.01, 1e12)  # 10^10 samples, some 800 GB
            self.assertIn("more than half", str(ctx.exception))
            for t_end, fs in ((math.nan, 20000), (0.01, math.nan), (0.01, 0.0)):
                with self.assertRaises(cagefree.CagefreeError) as ctx:
                    s.record(t_end, fs)
                self.assertIn("finite", str(ctx.exception))
            self.assertEqual(s.stat("time"), 0.0)  # nothing was run

    def test_stop_keeps_samples(self):
        with cagefree.Bearing() as b, cagefree.Simulation(b) as s:
            s.on_event(lambda e: e["type"] == "recess_enter")
            with self.assertRaises(cagefree.CagefreeError) as ctx:
                s.record(0.05, 10000)
            rows = ctx.exception.samples
            self.assertGreater(len(rows), 1)
            self.assertLess(rows[-1][0], 0.05)

    def test_equilibrium_and_balls(self):
        with cagefree.Bearing() as b, cagefree.Simulation(b, shaft_speed=0.0) as s:
            x, y, z = s.equilibrium()
            self.assertLess(y, 0.0)  # pushed down by the radial load
            self.assertGreater(z, 0.0)  # and onto the balls by the axial one
            self.assertEqual(s.ball(0, "angle"), 0.0)


class TestSimulationDefinition(unittest.TestCase, RangeMessages):
    BELOW = 1.5 * math.pi  # under the radial load (along -y), which a bunch must carry

    def test_options_from_a_definition(self):
        with cagefree.Bearing() as b:
            with cagefree.Simulation(b) as s:
                defaults = s.options()
            listed = cli("params")  # the CLI lists the default options after the bearing
            self.assertEqual(list(defaults), cagefree.option_names())
            for name, value in defaults.items():
                self.assertEqual(num(listed[name]), value, name)
            given = dict(integrator="rk4", bunch_angle=self.BELOW, ball_start="bunched",
                         first_ball_angle=0.3)
            with cagefree.Simulation(b, **given) as s:  # words for the whole-number options
                self.assertEqual(s.options(), dict(defaults, integrator=0, ball_start=1,
                                                   bunch_angle=self.BELOW,
                                                   first_ball_angle=0.3))
            with cagefree.Simulation(b, ball_start=1, bunch_angle=self.BELOW) as s:
                self.assertEqual(s["ball_start"], 1)  # or their numbers

    def test_option_errors_name_the_option_and_range(self):
        with cagefree.Bearing() as b:
            lo, hi, unit = cagefree.option_range("bunch_angle")
            self.assertEqual((lo, hi, unit), (-2 * math.pi, 2 * math.pi, "rad"))
            with self.assertRaises(cagefree.CagefreeError) as ctx:
                cagefree.Simulation(b, ball_start="bunched", bunch_angle=7.0)
            self.assertEqual(ctx.exception.code, -2)  # CF_EDOM
            self.assertEqual(self.named_range(ctx.exception, "bunch_angle"),
                             (7.0, lo, hi, "rad"))
            with self.assertRaises(cagefree.CagefreeError) as ctx:
                cagefree.Simulation(b, ball_start=2)
            self.assertEqual(self.named_range(ctx.exception, "ball_start")[:3], (2, 0, 1))
            with self.assertRaises(cagefree.CagefreeError) as ctx:
                cagefree.Simulation(b, ball_start="sideways")
            self.assertIn("'even' (0), 'bunched' (1)", str(ctx.exception))
            with cagefree.Simulation(b) as s, self.assertRaises(cagefree.CagefreeError) as ctx:
                s["first_ball_angle"] = -7.0  # one at a time: the same wording
            self.assertEqual(self.named_range(ctx.exception, "first_ball_angle")[0], -7.0)

    def test_bunched_start(self):
        """Every ball touching the one ahead, the group centred on bunch_angle."""
        with cagefree.Bearing() as b:
            # A group at the top, away from the radial load, leaves the ring
            # no equilibrium to start from on the paper's fixed contact
            # lines, and the error says what to do.
            with self.assertRaises(cagefree.CagefreeError) as ctx:
                cagefree.Simulation(b, ball_start="bunched", bunch_angle=0.5 * math.pi,
                                    contact_model="fixed_angle")
            self.assertEqual(ctx.exception.code, -6)  # CF_ENOROOT
            self.assertIn("start_at_equilibrium=0", str(ctx.exception))
            for options in (dict(start_at_equilibrium=0), dict(bunch_angle=self.BELOW),
                            dict(bunch_angle=-2.0)):
                with self.subTest(**options), \
                        cagefree.Simulation(b, ball_start="bunched", **options) as s:
                    centre = s["bunch_angle"]
                    gaps = s.balls("gap")
                    # The pattern puts neighbours 1e-12 of their angle beyond
                    # touching (some 1e-14 m here) so that rounding never
                    # presses them: a gap >= 0 and far below 1 nm is touching,
                    # against the millimetres of the free gap ahead of the last.
                    for gap in gaps[:-1]:
                        self.assertGreaterEqual(gap, 0.0)
                        self.assertLess(gap, 1e-9)
                    self.assertGreater(gaps[-1], 1e-3)
                    angles = s.balls("angle")  # wrapped to [0, 2 pi): unwrap the last
                    first = angles[0]
                    last = first + (angles[-1] - first) % (2 * math.pi)
                    # 1e-12 rad: each angle is a few roundings of sums near
                    # 2 pi (4e-16 rad each), far inside the tolerance
                    self.assertLess(abs(turn_difference(0.5 * (first + last), centre)), 1e-12)

    def test_first_ball_angle(self):
        """Even spacing 2 pi / N from ball 0 at first_ball_angle."""
        with cagefree.Bearing() as b:
            for first in (0.3, -2.5, 2 * math.pi):
                with self.subTest(first=first), \
                        cagefree.Simulation(b, first_ball_angle=first) as s:
                    n = s.ball_count
                    for j, angle in enumerate(s.balls("angle")):
                        # 1e-12 rad: the library and this line add 2 pi j / N
                        # in their own order, a few roundings of 4e-16 rad
                        self.assertLess(abs(turn_difference(
                            angle, first + 2 * math.pi * j / n)), 1e-12)

    def test_start_options_run_as_the_cli_runs_them(self):
        """A bunched and a first_ball_angle start advance 0.01 s, the same
        run as the CLI's with the same --set options."""
        want = simulate_both(self, 0.01, ball_start=cagefree.BALL_STARTS["bunched"],
                             bunch_angle=self.BELOW)
        self.assertGreater(int(want["collisions"]), 0)  # a touching group parts by collisions
        simulate_both(self, 0.01, first_ball_angle=0.3)


class TestStatic(unittest.TestCase):
    """static(): the ring's equilibrium and the bearing's stiffness matrix."""

    def test_deep_groove_bearing_with_clearance(self):
        # The bearing: no contact angle, 7.5 um of radial clearance.
        with cagefree.Bearing(contact_angle=0.0, radial_clearance=7.5e-6) as b, \
                cagefree.Simulation(b, first_ball_angle=1.5 * math.pi) as s:
            r = s.static()
            self.assertLess(r["y"], -7.5e-6)  # past the clearance, under -y
            self.assertEqual(r["inner_contact_angle"], 0.0)
            self.assertGreater(r["loaded_balls"], 0)
            k = [list(row) for row in r["stiffness"]]
            self.assertEqual(len(k), 5)
            # symmetric to rounding: the Hessian is summed in one order
            # per entry, so k[i][j] and k[j][i] are the same sums
            for i in range(5):
                for j in range(5):
                    self.assertAlmostEqual(k[i][j], k[j][i], delta=1e-9 * abs(k[i][i]))
            # the grooves hold the ring axially although no line is tilted
            self.assertGreater(k[2][2], 0.0)

    def test_free_tilts(self):
        # A moment load tilts a free ring; the dynamics starts from the
        # static pose, so the tilt read back at once is the static one.
        with cagefree.Bearing() as b, \
                cagefree.Simulation(b, ring_tilts=1, moment_x=2.0) as s:
            want = s.static()["tilt_x"]
            self.assertGreater(want, 0.0)
            s.advance(1e-4)
            got = s.ring_tilts()["tilt_x"]
            # 20 %: 0.1 ms is a tenth of the tilt mode's period, and the
            # balls' passage rocks the ring about its static tilt by less
            self.assertLess(abs(got - want), 0.2 * want)

    def test_centrifugal_needs_the_groove_model(self):
        with cagefree.Bearing() as b:
            for effect in ("centrifugal", "gyroscopic"):
                with self.assertRaises(cagefree.CagefreeError) as ctx:
                    cagefree.Simulation(b, contact_model="fixed_angle", **{effect: 1})
                self.assertEqual(ctx.exception.code, -2)  # CF_EDOM
                self.assertIn("groove", str(ctx.exception))
            with cagefree.Simulation(b, centrifugal=1, shaft_speed=2000.0) as s:
                r = s.static()
                self.assertGreater(r["inner_contact_angle"], r["outer_contact_angle"])
            with cagefree.Simulation(b, centrifugal=1, gyroscopic=1, shaft_speed=2000.0) as s:
                # the gyroscopic friction turns the outer line further
                self.assertLess(s.static()["outer_contact_angle"], r["outer_contact_angle"])

    def test_no_equilibrium_is_an_error(self):
        with cagefree.Bearing() as b, \
                cagefree.Simulation(b, ball_start="bunched", bunch_angle=0.5 * math.pi,
                                    contact_model="fixed_angle",
                                    start_at_equilibrium=0) as s:
            with self.assertRaises(cagefree.CagefreeError) as ctx:
                s.static()
            self.assertEqual(ctx.exception.code, -6)  # CF_ENOROOT
            self.assertIn("no equilibrium", str(ctx.exception))


class TestPlaceBalls(unittest.TestCase):
    """place_balls sets the whole set at once, checked as a set."""

    def even(self, s, shift=0.0):
        return [shift + 2 * math.pi * j / s.ball_count for j in range(s.ball_count)]

    def assert_angles(self, s, want):
        for got, angle in zip(s.balls("angle"), want):
            # 1e-12 rad: the library wraps each angle into [0, 2 pi), a
            # rounding or two of 4e-16 rad
            self.assertLess(abs(turn_difference(got, angle)), 1e-12)

    def test_rigid_rotation_beyond_the_free_gap(self):
        with cagefree.Bearing() as b, cagefree.Simulation(b) as s:
            shift = math.pi / s.ball_count  # half the spacing
            # the rotation moves each ball further along the pitch circle
            # than the free gap to the ball ahead: alone, every move overlaps
            self.assertGreater(0.5 * b["pitch_diameter"] * shift, b.free_gap())
            rotated = self.even(s, shift)
            for j in range(s.ball_count):
                with self.assertRaises(cagefree.CagefreeError):
                    s.place_ball(j, rotated[j], 0.0)
            self.assert_angles(s, self.even(s))  # each refusal left the set as it was
            speeds = [0.1 * (j + 1) for j in range(s.ball_count)]
            s.place_balls(rotated, speeds)
            self.assert_angles(s, rotated)
            self.assertEqual(s.balls("speed"), speeds)
            s.place_balls(rotated)  # speeds None: the rolling speed where each stands
            s.advance(0.01)
            self.assertEqual(s.stat("time"), 0.01)

    def test_refused_sets(self):
        with cagefree.Bearing() as b, cagefree.Simulation(b) as s:
            even = self.even(s)
            swapped = [even[1], even[0]] + even[2:]  # ball 1 behind ball 0
            # ball 1 moved back to 0.1 rad from ball 0: in order, but closer
            # than the 2 asin(D_w / d_m) = 0.42 rad of touching balls
            pressed = [even[0], even[0] + 0.1] + even[2:]
            for angles, words in ((swapped, "go round in order"),
                                  (pressed, "no two overlapping"),
                                  (even[:-1], "%d angles for %d balls"
                                   % (s.ball_count - 1, s.ball_count))):
                with self.assertRaises(cagefree.CagefreeError) as ctx:
                    s.place_balls(angles)
                self.assertEqual(ctx.exception.code, -2)  # CF_EDOM
                self.assertIn(words, str(ctx.exception))
                self.assert_angles(s, even)  # unchanged
            with self.assertRaises(cagefree.CagefreeError) as ctx:
                s.place_balls([float("nan")] + even[1:])
            self.assertEqual(ctx.exception.code, -1)  # CF_EINVAL
            with self.assertRaises(ValueError):
                s.place_balls(even, [0.0])  # one speed per ball, or none
            s.advance(1e-4)
            with self.assertRaises(cagefree.CagefreeError) as ctx:
                s.place_balls(even)
            self.assertIn("before the first advance", str(ctx.exception))


class TestSignal(unittest.TestCase):
    def test_statistics_match_cli_summary(self):
        """The CLI's RMS and peak of the acceleration equal the signal module's
        on the same samples of a default simulation."""
        simulate_both(self, 0.02)

    def test_spectrum_of_a_tone(self):
        n, fs = 1000, 2000.0
        x = [0.7 * math.cos(2 * math.pi * 120.0 * k / fs) for k in range(n)]
        with cagefree.FFT(n) as plan:
            amp = list(plan.amplitude(x, "hann"))
        freq = list(cagefree.frequencies(n, fs))
        k = amp.index(max(amp))
        self.assertEqual(freq[k], 120.0)
        self.assertAlmostEqual(amp[k], 0.7, delta=1e-12)  # a tone on a bin, gain corrected

    def test_chaos_measures_on_the_logistic_map(self):
        x = [0.3]
        for _ in range(2100):
            x.append(3.97 * x[-1] * (1 - x[-1]))
        self.assertGreater(cagefree.zero_one(x[100:]), 0.9)  # chaotic (test_signal.c)
        x = [0.3]
        for _ in range(3100):
            x.append(4.0 * x[-1] * (1 - x[-1]))
        lam, curve = cagefree.lyapunov(x[100:], dimension=1, fit_last=3)
        self.assertAlmostEqual(lam, math.log(2), delta=0.05 * math.log(2))  # the 5 %
        self.assertEqual(len(curve), 4)

    def test_poincare_of_a_circle(self):
        t = [0.01 * k for k in range(700)]
        u, v = cagefree.poincare(t, [math.cos(a) for a in t], [-math.sin(a) for a in t],
                                 2 * math.pi)
        self.assertEqual(len(u), 2)  # t = 0 and 2 pi lie in [0, 6.99]
        for a, b in zip(u, v):  # the cubic's error, (3/128) h^4 = 2.3e-10
            self.assertAlmostEqual(a, 1.0, delta=3e-10)
            self.assertAlmostEqual(b, 0.0, delta=3e-10)


if __name__ == "__main__":
    unittest.main(verbosity=1)
