"""tools/plot_run.py on a real short flight and on a synthetic log that has the /control and
/fdi groups the closed loop will write, so every panel kind is drawn now."""
import pathlib
import subprocess
import sys
import tempfile
import unittest

import h5py
import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from b747sim_testing import CONTROLS, PYTHON, ROOT, fly, png_header_and_distinct_rows  # noqa: E402

PLOT = str(ROOT / "tools" / "plot_run.py")
MODELS = ["nominal", "elevator_lock", "rudder_runaway"]


def fly_open_loop(path, *extra):
    fly("scenarios/nominal.yaml", path, "--set", "duration_s=20", "--set", "controller.kind=open_loop",
        "--set", "references=[]", *extra)


def plot(log, out_dir, *extra):
    return subprocess.run([PYTHON, PLOT, str(log), "-o", str(out_dir), *extra], cwd=ROOT,
                          capture_output=True, text=True, timeout=300)


def write_synthetic_log(path, seconds=60.0):
    """A log with the layout of docs/log-format.md: /plant at 100 Hz, /control and /fdi at 10 Hz,
    an enumerated QP status, a classifier mode with labels, and a fault plus a declaration."""
    strings = h5py.string_dtype("utf-8")
    t = np.arange(0.0, seconds, 0.01)
    t10 = np.arange(0.0, seconds, 0.1)
    with h5py.File(path, "w") as f:
        f.attrs["scenario_name"] = "synthetic"
        f.attrs["status"] = "completed"
        plant = f.create_group("plant")
        plant.attrs["rate_hz"] = 100.0
        signals = {
            "time_s": (t, "s"), "h_m": (980 - 2 * t, "m"), "V_tas_mps": (92.6 + 0.05 * t, "m/s"),
            "alpha_deg": (2 + 0.2 * np.sin(t / 5), "deg"), "beta_deg": (0.3 * np.sin(t / 3), "deg"),
            "phi_deg": (10 * np.sin(t / 10), "deg"), "theta_deg": (1 + np.cos(t / 7), "deg"),
            "psi_deg": (180 + 2 * t, "deg"), "x_north_m": (-92 * t, "m"), "y_east_m": (0.5 * t ** 2, "m"),
        }
        for name, (values, units) in signals.items():
            plant.create_dataset(name, data=values).attrs["units"] = units
        for i, c in enumerate(CONTROLS):
            units = "1" if c.startswith(("engine", "landing")) else "deg"
            value = 1.2 + 0.01 * i + 0.0 * t if c.startswith("engine") else np.sin(t / 4 + i) * (i % 7)
            plant.create_dataset(f"surfaces/{c}", data=value).attrs["units"] = units
            plant.create_dataset(f"commands/{c}", data=value).attrs["units"] = units
        control = f.create_group("control")
        control.attrs["rate_hz"] = 10.0
        control.create_dataset("time_s", data=t10).attrs["units"] = "s"
        refs = {"h_ref_m": 980 - 2 * t10, "psi_ref_deg": 180 + 2 * t10, "phi_ref_deg": 10 * np.sin(t10 / 10),
                "theta_ref_deg": 1 + np.cos(t10 / 7), "V_tas_ref_mps": 92.6 + 0 * t10,
                "beta_ref_deg": 0 * t10}
        for name, values in refs.items():
            control.create_dataset(f"reference/{name}", data=values).attrs["units"] = "1"
        control.create_dataset("spc/innovation_normalised", data=1 + 0.3 * np.abs(np.sin(t10))).attrs["units"] = "1"
        control.create_dataset("spc/cond_estimate_r11", data=10 ** (1 + t10 / 20)).attrs["units"] = "1"
        status = control.create_dataset("qp/status", data=np.where((t10 > 20) & (t10 < 22), 1, 0).astype(np.int32))
        status.attrs["units"] = "1"
        status.attrs["enum"] = "0=solved,1=max_iterations,2=infeasible,3=numerical_failure"
        fdi = f.create_group("fdi")
        fdi.attrs["rate_hz"] = 10.0
        fdi.create_dataset("time_s", data=t10).attrs["units"] = "s"
        switch = 1 / (1 + np.exp(-(t10 - 13) * 3))
        weights = {"nominal": 1 - switch, "elevator_lock": switch, "rudder_runaway": 0 * t10}
        for name, values in weights.items():
            fdi.create_dataset(f"weights/{name}", data=values).attrs["units"] = "1"
        mode = fdi.create_dataset("mode", data=np.where(t10 >= 13, 1, 0).astype(np.int32))
        mode.attrs["units"] = "1"
        mode.attrs.create("labels", MODELS, dtype=strings)
        events = f.create_group("events")
        events.create_dataset("time_s", data=[10.0, 13.0])
        events.create_dataset("kind", data=["fault", "declaration"], dtype=strings)
        events.create_dataset("text", data=["elevator lock at 2.33 deg", "elevator_lock"], dtype=strings)


class PlotRealFlight(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.dir = pathlib.Path(cls.tmp.name)
        fly_open_loop(cls.dir / "run.h5")
        fly_open_loop(cls.dir / "baseline.h5", "--seed", "7")

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_the_three_paper_figures_are_drawn(self):
        out = plot(self.dir / "run.h5", self.dir / "figs", "--baseline", str(self.dir / "baseline.h5"))
        self.assertEqual(out.returncode, 0, out.stderr)
        names = sorted(p.name for p in (self.dir / "figs").iterdir())
        # an open-loop log has no /control: the three plant figures and the classifier's (the
        # scenario flies the classifier under any controller)
        self.assertEqual(names, ["attitude_speed.png", "classifier.png", "controls.png", "trajectory.png"])
        for name in names:
            path = self.dir / "figs" / name
            self.assertGreater(path.stat().st_size, 30_000, name)
            width, height, depth, rows = png_header_and_distinct_rows(path)
            self.assertGreaterEqual(width, 1000, name)
            self.assertGreaterEqual(height, 700, name)
            self.assertGreater(rows, 10, f"{name} looks blank")
        self.assertEqual(sorted(out.stdout.split()), sorted(str(self.dir / "figs" / n) for n in names))

    def test_other_formats_and_bad_arguments(self):
        out = plot(self.dir / "run.h5", self.dir / "svg", "--format", "svg")
        self.assertEqual(out.returncode, 0, out.stderr)
        svg = (self.dir / "svg" / "attitude_speed.svg").read_text()
        self.assertIn("<svg", svg)
        self.assertIn("<!-- time [s] -->", svg)  # matplotlib keeps each text as a comment
        out = plot(self.dir / "missing.h5", self.dir / "none")
        self.assertEqual(out.returncode, 2)
        self.assertIn("no such log", out.stderr)


class PlotSyntheticClosedLoop(unittest.TestCase):
    def test_classifier_and_controller_panels_are_drawn_when_present(self):
        with tempfile.TemporaryDirectory() as tmp:
            log = pathlib.Path(tmp) / "synthetic.h5"
            write_synthetic_log(log)
            out = plot(log, pathlib.Path(tmp) / "figs")
            self.assertEqual(out.returncode, 0, out.stderr)
            names = sorted(p.name for p in (pathlib.Path(tmp) / "figs").iterdir())
            self.assertEqual(names, ["attitude_speed.png", "classifier.png", "controller.png",
                                     "controls.png", "trajectory.png"])
            for name in names:
                _, _, _, rows = png_header_and_distinct_rows(pathlib.Path(tmp) / "figs" / name)
                self.assertGreater(rows, 10, f"{name} looks blank")

    def test_labels_and_references_reach_the_figures(self):
        with tempfile.TemporaryDirectory() as tmp:
            log = pathlib.Path(tmp) / "synthetic.h5"
            write_synthetic_log(log)
            out = plot(log, pathlib.Path(tmp) / "figs", "--format", "svg")
            self.assertEqual(out.returncode, 0, out.stderr)
            classifier = (pathlib.Path(tmp) / "figs" / "classifier.svg").read_text()
            controller = (pathlib.Path(tmp) / "figs" / "controller.svg").read_text()
            attitude = (pathlib.Path(tmp) / "figs" / "attitude_speed.svg").read_text()
            for label in MODELS + ["unanticipated"]:
                self.assertIn(label, classifier)
            for label in ["solved", "max_iterations", "/control/qp/status", "/control/spc/cond_estimate_r11"]:
                self.assertIn(label, controller)
            for label in ["reference", "fault onset", "declaration"]:
                self.assertIn(label, attitude)


if __name__ == "__main__":
    unittest.main()
