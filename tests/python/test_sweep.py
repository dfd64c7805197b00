"""Tests of cagefree.sweep (examples/python/cagefree/_sweep.py): its rows
against `cagefree sweep`'s for the same grid, field for field and double
for double, on threads and on processes, with a point that fails, a
run long enough for the 0-1 test, and the columns of a housing and of a
sensor, which a sweep has only when it turns them on.

Run: python3 -m unittest discover -s tests/python  (make check does; the
tests need numpy and the CLI, examples/cagefree, built by make).
"""

import math
import os
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "examples", "python"))

import cagefree  # noqa: E402

try:
    import numpy  # noqa: F401
except ImportError:
    numpy = None

CLI = os.path.join(ROOT, "examples", "cagefree")


def cli_rows(grid, duration, settings):
    """The CLI's sweep of grid ({name: (first, last, steps)}) as a header and
    rows of text fields."""
    args = [CLI, "sweep", "--quiet", "--duration", repr(duration)]
    for name, (first, last, steps) in grid.items():
        args += ["--param", name, "--from", repr(first), "--to", repr(last),
                 "--steps", str(steps)]
    for name, value in settings.items():
        args += ["--set", "%s=%r" % (name, value)]
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "sweep.csv")
        subprocess.run(args + ["--out", out], check=True, stdout=subprocess.DEVNULL)
        with open(out) as f:
            lines = f.read().splitlines()
    return lines[0].split(","), [line.split(",") for line in lines[1:]]


@unittest.skipIf(numpy is None, "cagefree.sweep needs numpy")
@unittest.skipUnless(os.access(CLI, os.X_OK), "the CLI is not built (make)")
class TestSweep(unittest.TestCase):
    def assert_same_rows(self, grid, duration, settings, **how):
        rows = cagefree.sweep(grid, duration=duration, **how, **settings)
        names, want = cli_rows(grid, duration, settings)
        self.assertEqual(list(rows.dtype.names), names)
        self.assertEqual(len(rows), len(want))
        for k, fields in enumerate(want):
            for name, text in zip(names, fields):
                got = rows[k][name]
                if name == "status":
                    self.assertEqual(str(got), text, (k, name))
                elif text == "":
                    self.assertTrue(math.isnan(got), (k, name, got))
                else:  # the CLI prints digits that read back as the same double
                    self.assertEqual(float(text), float(got), (k, name))
        return rows

    def test_a_grid_gives_the_cli_rows_on_threads_and_processes(self):
        grid = {"damage_width": (0.0001, 0.0006, 2),
                "shaft_speed": (62.83185307179586, 188.49555921538757, 3)}
        for executor in ("threads", "processes"):
            rows = self.assert_same_rows(grid, 0.05, {}, executor=executor, workers=2)
            self.assertEqual(list(rows["index"]), list(range(6)))

    def test_a_failed_point_and_the_zero_one_test(self):
        # ring_mass 1e-4 kg under RK4 at a 1e-5 s step, undamped, its events
        # not located, blows up (tests/sweep.sh); 2 s at 3000 r/min give the
        # 0-1 test its 100 points
        rows = self.assert_same_rows({"ring_mass": (1e-4, 1.0, 2)}, 0.01,
                                     {"integrator": 0, "damping": 0.0, "step": 1e-5,
                                      "locate_events": 0.0})
        self.assertIn(rows[0]["status"], ("CF_ENONFINITE", "CF_ESTEPSIZE"))
        rows = self.assert_same_rows({"damage_width": (0.0003, 0.0003, 1)}, 2.0,
                                     {"shaft_speed": 314.1592653589793})
        self.assertFalse(math.isnan(rows[0]["zero_one_k"]))

    def test_a_swept_housing_gives_its_columns_empty_at_the_rigid_point(self):
        # housing_mass from 0: the sweep has the housing's columns (not the
        # sensor's), and point 0, rigid, has them NaN, the CLI's empty fields
        rows = self.assert_same_rows({"housing_mass": (0.0, 5.0, 2)}, 0.02, {})
        names = list(rows.dtype.names)
        self.assertEqual(names[-len(cagefree.SWEEP_HOUSING_MEASURES):],
                         list(cagefree.SWEEP_HOUSING_MEASURES))
        self.assertNotIn("rms_sensor_m_s2", names)
        for name in cagefree.SWEEP_HOUSING_MEASURES:
            self.assertTrue(math.isnan(rows[0][name]), name)
            self.assertFalse(math.isnan(rows[1][name]), name)

    def test_a_sensor_gives_its_columns(self):
        # every stage of the sensor, its noise from a seed, on a rigid housing
        settings = {"sensor_frequency": 3000.0, "antialias_order": 4, "sensor_noise": 0.5,
                    "sensor_seed": 3}
        rows = self.assert_same_rows({"damage_width": (0.0001, 0.0003, 2)}, 0.02, settings,
                                     executor="processes", workers=2)
        names = list(rows.dtype.names)
        self.assertEqual(names[-len(cagefree.SWEEP_SENSOR_MEASURES):],
                         list(cagefree.SWEEP_SENSOR_MEASURES))
        self.assertNotIn("rms_hax_m_s2", names)
        self.assertFalse(any(math.isnan(r["dominant_sensor_hz"]) for r in rows))

    def test_without_a_housing_or_a_sensor_the_columns_are_the_rings(self):
        # housing_stiffness and sensor_damping turn neither on
        rows = self.assert_same_rows({"housing_stiffness": (1e7, 5e7, 2)}, 0.02,
                                     {"sensor_damping": 0.1})
        self.assertEqual(list(rows.dtype.names),
                         ["index", "housing_stiffness", "points", "status"] +
                         list(cagefree.SWEEP_MEASURES))

    def test_grid_values_are_the_cli_grid(self):
        self.assertEqual(cagefree.grid_value(0.0, 1.0, 3, 1), 0.5)
        self.assertEqual(cagefree.grid_value(0.1, 0.7, 7, 6), 0.7)  # the last exactly
        self.assertEqual(cagefree.grid_value(2.0, 9.0, 1, 0), 2.0)

    def test_unknown_names_and_executors_are_refused(self):
        with self.assertRaises(ValueError) as ctx:
            cagefree.sweep({"damage_widht": (0.0, 1e-4, 2)}, duration=0.01)
        self.assertIn("damage_width", str(ctx.exception))  # the closest name
        with self.assertRaises(ValueError):
            cagefree.sweep({"damage_width": (0.0, 1e-4, 2)}, duration=0.01, executor="gpu")


if __name__ == "__main__":
    unittest.main()
