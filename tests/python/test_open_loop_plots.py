"""tools/plot_open_loop.py and tools/response_modes.py: the elevator doublet of
scenarios/open_loop/ is flown, drawn, and its phugoid and short period, read from the flown
response, agree with the eigenvalues of `b747sim linearize` at the same trim; the estimators
recover the known modes of analytic signals."""
import math
import pathlib
import subprocess
import sys
import tempfile
import unittest

import h5py
import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from b747sim_testing import PYTHON, ROOT, b747sim, fly, png_header_and_distinct_rows  # noqa: E402

sys.path.insert(0, str(ROOT / "tools"))
from response_modes import damped_period_s, identified_poles, pairs_and_roots, peak_period_s  # noqa: E402

DOUBLET = "scenarios/open_loop/elevator_doublet.yaml"
RIGID_BODY_AND_ALTITUDE = ["u_mps", "v_mps", "w_mps", "p_radps", "q_radps", "r_radps", "phi_rad",
                           "theta_rad", "h_m"]


def linearised_poles(lin_path, names):
    """Eigenvalues of the block of A over the named states."""
    with h5py.File(lin_path, "r") as f:
        a = f["A"][()]
        states = list(f["state_names"].asstr()[()])
    block = [states.index(n) for n in names]
    return np.linalg.eigvals(a[np.ix_(block, block)])


class Doublet(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.dir = pathlib.Path(cls.tmp.name)
        cls.log, cls.lin = cls.dir / "doublet.h5", cls.dir / "lin.h5"
        fly(DOUBLET, cls.log)
        out = subprocess.run([b747sim(), "linearize", DOUBLET, "-o", str(cls.lin)], cwd=ROOT,
                             capture_output=True, text=True, timeout=60)
        if out.returncode != 0:
            raise AssertionError(f"linearize failed ({out.returncode}):\n{out.stderr}")
        cls.plot = subprocess.run([PYTHON, str(ROOT / "tools" / "plot_open_loop.py"), str(cls.log), "-o",
                                   str(cls.dir / "figs"), "--lin", str(cls.lin)], cwd=ROOT,
                                  capture_output=True, text=True, timeout=120)
        with h5py.File(cls.log, "r") as f:
            cls.t = f["plant/time_s"][()]
            cls.V = f["plant/V_tas_mps"][()]
            cls.q = f["plant/q_degps"][()]
        poles = linearised_poles(cls.lin, RIGID_BODY_AND_ALTITUDE)
        cls.pairs = sorted((p for p in poles if p.imag > 0), key=abs)  # phugoid, Dutch roll, short period

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_the_figure_is_drawn_and_the_modes_printed(self):
        self.assertEqual(self.plot.returncode, 0, self.plot.stderr)
        png = self.dir / "figs" / "elevator_doublet.png"
        self.assertEqual(self.plot.stdout.splitlines()[0], str(png))
        width, height, _, rows = png_header_and_distinct_rows(png)
        self.assertGreaterEqual(width, 1000)
        self.assertGreaterEqual(height, 700)
        self.assertGreater(rows, 10, "the figure looks blank")
        self.assertIn("phugoid: period", self.plot.stdout)
        self.assertIn("short_period: wn", self.plot.stdout)

    def test_the_phugoid_period_from_the_airspeed_peaks_matches_the_linearisation(self):
        # The flight has the altitude-density coupling that CR-2144's mode table leaves out; with
        # h in the block, the linear phugoid is the one the aircraft flies. Measured 52.03 s
        # against 52.03 s; 1 % leaves room for the doublet's small nonlinearity.
        phugoid = self.pairs[0]
        expected_s = 2 * math.pi / phugoid.imag
        measured_s = peak_period_s(self.t, self.V, 15.0, self.t[-1])
        self.assertAlmostEqual(measured_s / expected_s, 1.0, delta=0.01,
                               msg=f"measured {measured_s:.2f} s, linearised {expected_s:.2f} s")
        # ... and the coupling is what the measurement sees: the mode table's 53.2 s is further off.
        with h5py.File(self.lin, "r") as f:
            table_s = damped_period_s(float(f["modes/phugoid_wn_radps"][()]), float(f["modes/phugoid_zeta"][()]))
        self.assertLess(abs(measured_s - expected_s), abs(measured_s - table_s))

    def test_the_short_period_identified_from_q_matches_the_linearisation(self):
        # Prony on q after the doublet's last step (9.1 s): measured wn 0.918, zeta 0.608 against
        # 0.929, 0.608; the rest of the gap is the doublet's nonlinearity and the servo lags
        # that the 5-pole fit leaves out.
        pairs, _ = pairs_and_roots(identified_poles(self.t, self.q, 9.3, self.t[-1], 5))
        wn, zeta = pairs[-1]
        short_period = self.pairs[-1]
        self.assertAlmostEqual(wn / abs(short_period), 1.0, delta=0.03)
        self.assertAlmostEqual(zeta, -short_period.real / abs(short_period), delta=0.02)


class Estimators(unittest.TestCase):
    """Signals whose modes are known exactly, sampled at the log's 100 Hz."""
    t = np.arange(0.0, 120.0, 0.01)
    wn, zeta, tau = 0.7, 0.1, 1.5

    def signal(self, trend_per_s=0.0):
        sigma, wd = self.zeta * self.wn, self.wn * math.sqrt(1 - self.zeta ** 2)
        return (2.0 + trend_per_s * self.t + np.exp(-sigma * self.t) * np.cos(wd * self.t + 0.3)
                + 0.5 * np.exp(-self.t / self.tau))

    def test_peak_period_with_and_without_a_trend(self):
        expected = damped_period_s(self.wn, self.zeta)
        self.assertAlmostEqual(peak_period_s(self.t, self.signal(), 5.0, 60.0), expected, delta=0.005 * expected)
        # a trend shifts peaks and troughs apart; same-kind spacing does not see it
        self.assertAlmostEqual(peak_period_s(self.t, self.signal(0.004), 5.0, 60.0), expected, delta=0.01 * expected)

    def test_prony_recovers_the_pair_and_the_root(self):
        pairs, roots = pairs_and_roots(identified_poles(self.t, self.signal(), 0.0, 60.0, 3))
        self.assertEqual(len(pairs), 1)
        self.assertAlmostEqual(pairs[0][0], self.wn, delta=1e-6)
        self.assertAlmostEqual(pairs[0][1], self.zeta, delta=1e-6)
        self.assertAlmostEqual(roots[0], self.tau, delta=1e-6)

    def test_too_short_a_window_is_an_error(self):
        with self.assertRaises(ValueError):
            peak_period_s(self.t, self.signal(), 0.0, 3.0)
        with self.assertRaises(ValueError):
            identified_poles(self.t, self.signal(), 0.0, 0.5, 4)


if __name__ == "__main__":
    unittest.main()
