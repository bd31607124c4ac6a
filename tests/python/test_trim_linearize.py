"""b747sim trim and b747sim linearize on the CR-2144 validation scenarios: the printed trim,
the exit codes, the layout of lin.h5, and the modes against the published CR-2144 values
(Tables IX-5, IX-9; shared/reference/b747-data.md section 5) through the command line."""
import math
import pathlib
import subprocess
import sys
import unittest

import h5py
import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from b747sim_testing import ROOT, TempDirTest, b747sim  # noqa: E402

FC1 = str(ROOT / "scenarios" / "validation" / "cr2144_fc1.yaml")
FC2 = str(ROOT / "scenarios" / "validation" / "cr2144_fc2.yaml")

# CR-2144 Table IX-5 / IX-9: (phugoid wn, zeta), (short period wn, zeta), (Dutch roll wn, zeta),
# roll 1/T_R, spiral 1/T_s
PUBLISHED = {
    "FC2": dict(phugoid=(0.127, 0.0228), short_period=(0.910, 0.629), dutch_roll=(0.746, 0.107),
                roll_inv_T=1.23, spiral_inv_T=0.0465),
    "FC1": dict(phugoid=(0.152, 0.0417), short_period=(0.771, 0.616), dutch_roll=(0.735, 0.0878),
                roll_inv_T=1.11, spiral_inv_T=0.0427),
}
TABLE2_OUTPUTS = ["phi_rad", "theta_rad", "psi_rad", "V_tas_mps", "alpha_rad", "beta_rad", "h_m"]


def run(*args):
    return subprocess.run([b747sim(), *args], capture_output=True, text=True, cwd=ROOT, timeout=120)


def table_row(stdout, label):
    """The numbers of one row of a printed table, up to its unit ('-' reads as NaN)."""
    for line in stdout.splitlines():
        if not line.startswith("  " + label + " "):
            continue
        values = []
        for token in line[len(label) + 2:].split():
            if token == "-":
                values.append(math.nan)
                continue
            try:
                values.append(float(token))
            except ValueError:
                break
        return values
    raise AssertionError(f"no row '{label}' in:\n{stdout}")


class Trim(unittest.TestCase):
    def test_prints_the_trim_table_at_fc2(self):
        out = run("trim", FC2)
        self.assertEqual(out.returncode, 0, out.stderr)
        for label in ["alpha", "theta", "phi", "beta", "flap", "stabilizer", "elevator", "aileron",
                      "rudder", "EPR", "thrust", "residual norm", "iterations"]:
            table_row(out.stdout, label)
        (alpha,) = table_row(out.stdout, "alpha")
        (theta,) = table_row(out.stdout, "theta")
        (stab,) = table_row(out.stdout, "stabilizer")
        # CR-2144 Table IX-3: alpha0 5.70 deg, stabiliser -2.1 deg at FC2
        self.assertAlmostEqual(alpha, 5.70, delta=0.2)
        self.assertAlmostEqual(stab, -2.1, delta=0.1)
        # level flight, wings level, no sideslip: flight path = theta - alpha = 0
        self.assertAlmostEqual(theta - alpha, 0.0, delta=1e-3)
        self.assertEqual(table_row(out.stdout, "flap"), [20.0, 20.0])
        self.assertEqual(table_row(out.stdout, "elevator"), [0.0] * 4)  # held; the stabiliser trims
        epr = table_row(out.stdout, "EPR")
        thrust = table_row(out.stdout, "thrust")
        self.assertEqual(len(epr), 4)
        self.assertEqual(len(thrust), 4)
        self.assertTrue(all(1.0 < e < 1.5 for e in epr), epr)
        self.assertTrue(all(t > 0 for t in thrust), thrust)
        (residual,) = table_row(out.stdout, "residual norm")
        self.assertLess(residual, 1e-8)  # the TrimSpec default tolerance
        (iterations,) = table_row(out.stdout, "iterations")
        self.assertGreaterEqual(iterations, 1)

    def test_fc1_trims_flaps_30_gear_down(self):
        out = run("trim", FC1)
        self.assertEqual(out.returncode, 0, out.stderr)
        self.assertIn("gear down", out.stdout)
        self.assertEqual(table_row(out.stdout, "flap"), [30.0, 30.0])
        (alpha,) = table_row(out.stdout, "alpha")
        # published 8.50 deg; the model trims lower because it carries the thrust's lift
        # (docs/aircraft-model.md, section 3)
        self.assertAlmostEqual(alpha, 8.5, delta=0.6)

    def test_set_overrides_the_initial_condition(self):
        out = run("trim", FC2, "--set", "initial.flight_path_deg=3")
        self.assertEqual(out.returncode, 0, out.stderr)
        (alpha,) = table_row(out.stdout, "alpha")
        (theta,) = table_row(out.stdout, "theta")
        self.assertAlmostEqual(theta - alpha, 3.0, delta=1e-3)

    def test_an_untrimmable_condition_exits_2_with_the_trim_error(self):
        out = run("trim", FC2, "--set", "initial.V_tas_mps=35")
        self.assertEqual(out.returncode, 2, out.stdout)
        self.assertIn("cannot trim", out.stderr)
        self.assertEqual(out.stdout, "")

    def test_a_bad_scenario_exits_2(self):
        out = run("trim", FC2, "--set", "initial.no_such_key=1")
        self.assertEqual(out.returncode, 2)
        self.assertIn("no_such_key", out.stderr)


class Linearize(TempDirTest):
    def linearize(self, scenario, *extra):
        path = self.dir / "lin.h5"
        out = run("linearize", scenario, "-o", str(path), *extra)
        self.assertEqual(out.returncode, 0, out.stderr)
        self.assertIn(str(path), out.stdout)
        return path, out.stdout

    def test_file_layout(self):
        path, _ = self.linearize(FC2)
        with h5py.File(path, "r") as f:
            names = [s.decode() if isinstance(s, bytes) else s for s in f["state_names"][:]]
            inputs = [s.decode() if isinstance(s, bytes) else s for s in f["input_names"][:]]
            outputs = [s.decode() if isinstance(s, bytes) else s for s in f["output_names"][:]]
            n = len(names)
            self.assertEqual(n, 12 + 30)
            self.assertEqual(names[:3], ["u_mps", "v_mps", "w_mps"])
            self.assertEqual(names[12], "right_inner_aileron_position")
            self.assertEqual(len(inputs), 30)
            self.assertEqual(inputs[20], "stabilizer_command")
            self.assertEqual(outputs, TABLE2_OUTPUTS)
            A, B, C, D = (f[k][:] for k in ("A", "B", "C", "D"))
            for m in (A, B, C, D):
                self.assertEqual(m.dtype, np.float64)
                self.assertTrue(np.all(np.isfinite(m)))
            self.assertEqual(A.shape, (n, n))
            self.assertEqual(B.shape, (n, 30))
            self.assertEqual(C.shape, (7, n))
            self.assertEqual(D.shape, (7, 30))
            s = {k: i for i, k in enumerate(names)}
            o = {k: i for i, k in enumerate(outputs)}
            # row = derivative, column = state: phi' = p + ..., theta' = q cos(phi) - r sin(phi)
            self.assertAlmostEqual(A[s["phi_rad"], s["p_radps"]], 1.0, places=6)
            self.assertAlmostEqual(A[s["theta_rad"], s["q_radps"]], 1.0, places=6)
            self.assertAlmostEqual(A[s["p_radps"], s["phi_rad"]], 0.0, places=9)
            # the outputs measure states directly; nothing feeds through from the commands
            for k in ("phi_rad", "theta_rad", "h_m"):
                self.assertAlmostEqual(C[o[k], s[k]], 1.0, places=6)
            np.testing.assert_array_equal(D, 0.0)
            # a first-order servo: x' = (u - x)/tau, so A[i, i] = -B[i, command]
            i = s["stabilizer_position"]
            self.assertLess(A[i, i], 0.0)
            self.assertAlmostEqual(A[i, i] + B[i, inputs.index("stabilizer_command")], 0.0, places=6)
            units = [u.decode() if isinstance(u, bytes) else u for u in f["state_units"][:]]
            self.assertEqual(units[:6], ["m/s"] * 3 + ["rad/s"] * 3)
            self.assertEqual(units[s["engine_1_position"]], "1 (EPR)")
            self.assertIn("per", f["A"].attrs["units"])
            self.assertEqual(f["A"].attrs["rows"], "state_names")
            self.assertEqual(f["B"].attrs["columns"], "input_names")
            self.assertEqual(f["C"].attrs["rows"], "output_names")
            # the operating point: level at sea level, the stabiliser trim of the table
            x0, u0 = f["x0"][:], f["u0"][:]
            self.assertEqual(x0.shape, (n,))
            self.assertEqual(u0.shape, (30,))
            self.assertAlmostEqual(x0[s["h_m"]], 0.0, places=9)
            self.assertAlmostEqual(math.hypot(*x0[0:3]), 278 * 0.3048, places=6)
            self.assertAlmostEqual(math.degrees(u0[20]), -2.1, delta=0.1)
            self.assertIn("name: cr2144_fc2", f.attrs["scenario"])
            self.assertRegex(f.attrs["version"], r"^\d+\.\d+\.\d+")
            self.assertLess(float(f.attrs["trim_residual_norm"]), 1e-8)
            self.assertLess(float(f.attrs["max_step_disagreement"]), 1e-4)

    def test_modes_are_the_eigenvalues_of_the_written_matrix(self):
        path, _ = self.linearize(FC2)
        with h5py.File(path, "r") as f:
            A = f["A"][:]
            lam = np.linalg.eigvals(A[:8, :8])  # [u v w p q r phi theta]
            modes = {k: float(f["modes"][k][()]) for k in f["modes"]}
        osc = sorted((l for l in lam if l.imag > 1e-9), key=abs)
        real = sorted((l.real for l in lam if abs(l.imag) <= 1e-9), key=abs)
        wn = [abs(l) for l in osc]
        # three oscillatory pairs (phugoid, Dutch roll, short period) and two real roots
        self.assertEqual(len(osc), 3)
        for key in ("phugoid_wn_radps", "dutch_roll_wn_radps", "short_period_wn_radps"):
            self.assertTrue(any(abs(w - modes[key]) < 1e-9 * w for w in wn), (key, wn))
        taus = [-1.0 / r for r in real if r != 0.0]
        for key in ("roll_tau_s", "spiral_tau_s"):
            self.assertTrue(any(abs(t - modes[key]) < 1e-9 * abs(t) for t in taus), (key, taus))

    def check_published(self, label, modes, skip=()):
        pub = PUBLISHED[label]
        got = {
            "phugoid_wn": (modes["phugoid_wn_radps"], pub["phugoid"][0], 0.02 * pub["phugoid"][0]),
            "phugoid_zeta": (modes["phugoid_zeta"], pub["phugoid"][1], 0.005),
            "short_period_wn": (modes["short_period_wn_radps"], pub["short_period"][0],
                                0.02 * pub["short_period"][0]),
            "short_period_zeta": (modes["short_period_zeta"], pub["short_period"][1],
                                  0.02 * pub["short_period"][1]),
            "dutch_roll_wn": (modes["dutch_roll_wn_radps"], pub["dutch_roll"][0],
                              0.02 * pub["dutch_roll"][0]),
            "dutch_roll_zeta": (modes["dutch_roll_zeta"], pub["dutch_roll"][1],
                                0.02 * pub["dutch_roll"][1]),
            "roll_inv_T": (1.0 / modes["roll_tau_s"], pub["roll_inv_T"], 0.02 * pub["roll_inv_T"]),
            "spiral_inv_T": (1.0 / modes["spiral_tau_s"], pub["spiral_inv_T"],
                             0.02 * pub["spiral_inv_T"]),
        }
        for key, (value, published, tol) in got.items():
            if key in skip:
                continue
            with self.subTest(mode=key):
                self.assertAlmostEqual(value, published, delta=tol, msg=f"{label} {key}")

    def test_fc2_modes_match_cr2144(self):
        path, stdout = self.linearize(FC2)
        with h5py.File(path, "r") as f:
            modes = {k: float(f["modes"][k][()]) for k in f["modes"]}
            self.assertEqual(f["modes/short_period_wn_radps"].attrs["units"], "rad/s")
            self.assertEqual(f["modes/roll_tau_s"].attrs["units"], "s")
        self.assertEqual(set(modes), {"short_period_wn_radps", "short_period_zeta", "phugoid_wn_radps",
                                      "phugoid_zeta", "dutch_roll_wn_radps", "dutch_roll_zeta",
                                      "roll_tau_s", "spiral_tau_s"})
        self.check_published("FC2", modes)
        # the printed table says what the file says (to its 4 or 3 decimals)
        wn, zeta, _ = table_row(stdout, "short period")
        self.assertAlmostEqual(wn, modes["short_period_wn_radps"], delta=5e-5)
        self.assertAlmostEqual(zeta, modes["short_period_zeta"], delta=5e-5)
        wn, zeta, _ = table_row(stdout, "phugoid")
        self.assertAlmostEqual(wn, modes["phugoid_wn_radps"], delta=5e-5)
        self.assertAlmostEqual(zeta, modes["phugoid_zeta"], delta=5e-5)
        wn, zeta, _ = table_row(stdout, "Dutch roll")
        self.assertAlmostEqual(wn, modes["dutch_roll_wn_radps"], delta=5e-5)
        self.assertAlmostEqual(zeta, modes["dutch_roll_zeta"], delta=5e-5)
        self.assertAlmostEqual(table_row(stdout, "roll")[2], modes["roll_tau_s"], delta=5e-4)
        self.assertAlmostEqual(table_row(stdout, "spiral")[2], modes["spiral_tau_s"], delta=5e-4)

    def test_fc1_modes_match_cr2144_where_the_plant_gate_does(self):
        # phugoid wn (-2.0 %) and Dutch-roll damping (-5.1 %) miss at FC1 for a documented reason
        # (the published trim neglects the thrust's lift; docs/aircraft-model.md, section 3);
        # the plant's own gate (Fc1ModesMatchCr2144) leaves the same two out.
        path, _ = self.linearize(FC1)
        with h5py.File(path, "r") as f:
            modes = {k: float(f["modes"][k][()]) for k in f["modes"]}
        self.check_published("FC1", modes, skip=("phugoid_wn", "dutch_roll_zeta"))

    def test_output_is_required_and_an_unwritable_file_exits_4(self):
        self.assertEqual(run("linearize", FC2).returncode, 2)
        out = run("linearize", FC2, "-o", str(self.dir / "no" / "such" / "dir" / "lin.h5"))
        self.assertEqual(out.returncode, 4, out.stdout)
        self.assertIn("lin.h5", out.stderr)

    def test_an_untrimmable_condition_writes_nothing(self):
        path = self.dir / "lin.h5"
        out = run("linearize", FC2, "-o", str(path), "--set", "initial.V_tas_mps=35")
        self.assertEqual(out.returncode, 2)
        self.assertIn("cannot trim", out.stderr)
        self.assertFalse(path.exists())


if __name__ == "__main__":
    unittest.main()
