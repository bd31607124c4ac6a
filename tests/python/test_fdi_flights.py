"""The classifier in the nonlinear flight (app/include/app/fault_monitor.h), flown under the
baseline autopilot so the result does not depend on the SPC's tuning (the roll-in test flies
the SPC too): no declaration over the
whole paper trajectory (heading change, descent) in light and moderate turbulence and none; the paper's elevator lock
classified as the elevator fault by T = 28 s; the rudder runaway declared unanticipated by
T = 23.2 s (the paper's times, Sec. V). Fixed seeds; the many-seed figures are in docs/fdi.md."""
import os
import pathlib
import subprocess
import sys
import tempfile
import unittest

import h5py
import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from b747sim_testing import ROOT, text  # noqa: E402


def fly(tmp, scenario, *args, controller="baseline"):
    log = pathlib.Path(tmp) / (scenario + ".h5")
    out = subprocess.run([os.environ["B747SIM"], str(ROOT / "scenarios" / (scenario + ".yaml")),
                          "--set", "controller.kind=" + controller, "-o", str(log), "-q", *args],
                         capture_output=True, text=True, cwd=ROOT, timeout=300)
    return out, log


def declarations(log):
    """(first declared label and time, or None), the labels, the SPC input set if any."""
    with h5py.File(log, "r") as f:
        mode = f["fdi/mode"][:]
        t = f["fdi/time_s"][:]
        labels = [text(l) for l in f["fdi/mode"].attrs["labels"]]
        events = [(float(a), text(b), text(c)) for a, b, c in
                  zip(f["events/time_s"][:], f["events/kind"][:], f["events/text"][:])]
    hits = np.nonzero(mode)[0]
    if not len(hits):
        return None, events
    k = hits[0]
    return ("unanticipated" if mode[k] < 0 else labels[mode[k]], float(t[k])), events


class ClassifierInFlight(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()

    def tearDown(self):
        self.tmp.cleanup()

    def test_nominal_paper_trajectory_has_no_declaration(self):
        for seed in ("1", "2"):
            out, log = fly(self.tmp.name, "nominal", "--seed", seed)
            self.assertEqual(out.returncode, 0, out.stderr)
            first, events = declarations(log)
            self.assertIsNone(first, f"seed {seed}: {first}")
            # the turn and the descent were linearised about, not in, the deviations
            with h5py.File(log, "r") as f:
                banks = np.unique(f["fdi/operating_point/bank_deg"][:])
                heights = np.unique(f["fdi/operating_point/h_m"][:])
            self.assertGreater(banks.max(), 15.0)
            self.assertLess(heights.min(), 500.0)  # rebuilt in the descent, 200 m steps

    def test_the_roll_in_to_the_heading_change_is_explained(self):
        # The two light-turbulence seeds of scenarios/campaigns/paper_200.yaml that were declared
        # unanticipated in the roll-in (108 and 113 s) while the bank linearised the kinematics;
        # 652464 was the baseline campaign's only false alarm too (112 s).
        for seed, controller in (("946593", "spc"), ("652464", "spc"), ("652464", "baseline")):
            out, log = fly(self.tmp.name, "nominal", "--seed", seed, controller=controller)
            self.assertEqual(out.returncode, 0, out.stderr)
            first, _ = declarations(log)
            self.assertIsNone(first, f"seed {seed}, {controller}: {first}")

    def test_the_spc_flies_the_roll_in_without_an_aileron_limit_cycle(self):
        # Seed 11: with an exact penalty on its soft alpha bound (12 deg) the SPC went bang-bang
        # once the roll-in's predicted alpha touched it, swung the ailerons +-15 deg at their rate
        # limit, banked to 31.5 deg and was declared unanticipated at 109.7 s (docs/fdi.md).
        out, log = fly(self.tmp.name, "nominal", "--seed", "11", "--set", "duration_s=300",
                       controller="spc")
        self.assertEqual(out.returncode, 0, out.stderr)
        first, _ = declarations(log)
        self.assertIsNone(first)
        with h5py.File(log, "r") as f:
            t, phi = f["plant/time_s"][:], f["plant/phi_deg"][:]
        roll_in = (t >= 100) & (t < 130)
        self.assertLess(np.abs(phi[roll_in]).max(), 28.0)  # the outer loop's limit is 25 deg

    def test_moderate_and_no_turbulence_raise_no_declaration_either(self):
        # the bank's gust model follows the scenario's intensity (never below light's)
        for intensity in ("moderate", "off"):
            out, log = fly(self.tmp.name, "nominal", "--set", "turbulence.intensity=" + intensity)
            self.assertEqual(out.returncode, 0, out.stderr)
            first, _ = declarations(log)
            self.assertIsNone(first, f"{intensity}: {first}")

    def declared_within(self, scenario, expected, latest_s, *overrides):
        """Flies 18 s of level flight into the fault and asserts the first declaration."""
        out, log = fly(self.tmp.name, scenario, "--set", "duration_s=45", "--set", "references=[]", *overrides)
        self.assertEqual(out.returncode, 0, out.stderr)
        (label, t), events = declarations(log)
        self.assertEqual(label, expected)
        self.assertGreater(t, 18.0)
        self.assertLessEqual(t, latest_s, expected)
        self.assertIn((round(t, 6), "fdi", "declared " + expected), [(round(a, 6), b, c) for a, b, c in events])

    def test_elevator_lock_is_classified_as_the_elevator_fault_by_28_s(self):
        self.declared_within("elevator_lock", "elevator_lock", 28.0)

    def test_rudder_runaway_is_declared_unanticipated_by_23_2_s(self):
        self.declared_within("rudder_runaway", "unanticipated", 23.2)

    def test_faults_beyond_the_paper_are_told_apart(self):
        ailerons = "[left_inner_aileron, right_inner_aileron, left_outer_aileron, right_outer_aileron]"
        cases = {
            "stabilizer_runaway": "[{t_s: 18, kind: runaway, controls: [stabilizer], target_deg: 2, rate_deg_s: 0.5}]",
            "aileron_lock": "[{t_s: 18, kind: lock_in_place, controls: " + ailerons + "}]",
            "unanticipated": "[{t_s: 18, kind: engine_failure, controls: [engine_1]}]",
        }
        for expected, faults in cases.items():
            self.declared_within("nominal", expected, 28.0, "--set", "faults=" + faults)


if __name__ == "__main__":
    unittest.main()
